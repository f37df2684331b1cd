#include "tools/cli_util.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>
#include <vector>

namespace emnav::tools {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  for (auto& item : splitCommas(text))
    if (!item.empty()) out.push_back(std::move(item));
  return out;
}

std::string joinList(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
  return out;
}

namespace {

// "a,b,c" converted item by item (convert is std::stof, std::stoi, ...); false when an item
// is not a whole number of that kind.
template <class T, class Convert>
bool parseCommaSeparated(const std::string& text, Convert convert, std::vector<T>& out) {
  for (const auto& item : splitCommas(text)) {
    try {
      std::size_t used = 0;
      out.push_back(convert(item, &used));
      if (used != item.size()) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return true;
}

}  // namespace

Eigen::Vector3f parseVec3(const std::string& option, const std::string& text) {
  std::vector<float> v;
  if (!parseCommaSeparated(
          text, [](const std::string& t, std::size_t* used) { return std::stof(t, used); }, v))
    throw Error(option, "expected three numbers x,y,z, got '" + text + "'");
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw Error(option, "expected three finite numbers x,y,z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::stringstream ss(text);
  if (!(ss >> w >> x >> h) || (x != 'x' && x != 'X') || (ss >> extra) || w <= 0 || h <= 0 || w > 16384 || h > 16384)
    throw Error(option, "expected a size WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
  return {w, h};
}

void writeConfig(const std::filesystem::path& dir, const std::string& command, const nlohmann::json& options) {
  nlohmann::json j;
  j["command"] = command;
  j["options"] = options;
  writeJsonAtomic(dir / "config.json", j);
}

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n ? int(n) : 1;
}

// glibc's malloc with transparent huge pages for its heap (GLIBC_TUNABLES is read at process
// start only, hence the re-exec), for the training commands: measured on this machine with the in-process keep-heap
// tuning already on, small preset, batch 32, 6 generated houses: 7 % less CPU per run
// (docs/results/agent-notebook.md). Skipped when GLIBC_TUNABLES is set at all (`GLIBC_TUNABLES= emnav train`
// opts out) or /proc/self is unavailable. libgomp, too, reads OMP_WAIT_POLICY only when it loads: passive
// threads sleep at a barrier instead of spinning, which is what lets the view CNN use 2 threads next to
// other work (docs/results/README.md, the demo's time).
void reexecForTraining(bool passive_openmp) {
  const bool heap = !std::getenv("GLIBC_TUNABLES"), omp = passive_openmp && !std::getenv("OMP_WAIT_POLICY");
  if (!heap && !omp) return;
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  for (std::size_t i = 0; i < all.size();) {
    const std::size_t end = all.find('\0', i);
    args.push_back(all.substr(i, end == std::string::npos ? std::string::npos : end - i));
    if (end == std::string::npos) break;
    i = end + 1;
  }
  if (args.empty()) return;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (heap) ::setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1);
  if (omp) ::setenv("OMP_WAIT_POLICY", "passive", 1);
  std::fflush(nullptr);
  ::execv("/proc/self/exe", argv.data());
  if (heap) ::unsetenv("GLIBC_TUNABLES");  // exec failed: carry on as we are
  if (omp) ::unsetenv("OMP_WAIT_POLICY");
}

std::vector<int> parseIntList(const std::string& opt, const std::string& s) {
  std::vector<int> v;
  if (!parseCommaSeparated(
          s, [](const std::string& t, std::size_t* used) { return std::stoi(t, used); }, v) ||
      std::any_of(v.begin(), v.end(), [](int x) { return x <= 0; }))
    throw Error(opt, "expected positive integers separated by commas, got '" + s + "'");
  if (v.empty()) throw Error(opt, "empty list");
  return v;
}

}  // namespace emnav::tools
