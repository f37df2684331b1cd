#include "tools/cli_util.h"

#include "assets/atomic_file.h"
#include "assets/error.h"

#include <sstream>
#include <thread>
#include <vector>

namespace emnav::tools {

Eigen::Vector3f parseVec3(const std::string& option, const std::string& text) {
  std::vector<float> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stof(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw Error(option, "expected three numbers x,y,z, got '" + text + "'");
    }
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw Error(option, "expected three finite numbers x,y,z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::stringstream ss(text);
  if (!(ss >> w >> x >> h) || (x != 'x' && x != 'X') || (ss >> extra) || w <= 0 || h <= 0 || w > 16384 ||
      h > 16384)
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

}  // namespace emnav::tools
