#include "assets/core/atomic_file.h"

#include "assets/core/error.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace emnav {
namespace fs = std::filesystem;

namespace {
std::string uniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  return ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Temporaries of `target` (TARGET.tmp.PID.N) whose process is gone: what a kill -9 left.
void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = target.filename().string() + ".tmp.";
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    char* rest = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &rest, 10);
    if (pid <= 0 || rest == nullptr || *rest != '.' || pid == ::getpid()) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to ask)
    std::error_code rm;
    fs::remove_all(it->path(), rm);
  }
}
}  // namespace

fs::path finalPath(const fs::path& p) {
  fs::path out;
  for (const auto& part : p) {
    std::string name = part.string();
    const auto at = name.find(".tmp.");
    if (at != std::string::npos && at > 0 && name.find_first_not_of("0123456789.", at + 5) == std::string::npos)
      name.resize(at);
    out /= name;
  }
  return out;
}

AtomicPath::AtomicPath(fs::path target) : target_(std::move(target)) {
  tmp_ = target_;
  tmp_ += uniqueSuffix();
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
  removeStaleTemporaries(target_);
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicPath::commit() {
  std::error_code ec;
  if (fs::is_directory(target_) && fs::is_directory(tmp_)) {
    // Swapped in one step, so that a kill at any moment leaves the old folder or the new one
    // at the target, never neither; the old one, now under the temporary's name, goes after.
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(tmp_, ec);
      return;
    }
    fs::remove_all(target_, ec);  // a file system without RENAME_EXCHANGE
  }
  fs::rename(tmp_, target_, ec);
  if (ec) throw Error(target_.string(), "cannot write: " + ec.message());
  committed_ = true;
}

void writeFileAtomic(const fs::path& path, std::string_view bytes, const fs::path& shown) {
  AtomicPath out(path);
  {
    errno = 0;
    std::ofstream f(out.tmp(), std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f)
      throw Error(finalPath(shown.empty() ? path : shown).string(),
                  std::string("cannot write file") + (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
  }
  out.commit();
}

void writeJsonAtomic(const fs::path& path, const nlohmann::json& j, int indent) {
  writeFileAtomic(path, j.dump(indent) + "\n");
}

std::string readFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string(), "no such file");
  if (fs::is_directory(path, ec)) throw Error(path.string(), "is a directory, expected a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path.string(), "cannot open for reading");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw Error(path.string(), "read error");
  return ss.str();
}

nlohmann::json readJson(const fs::path& path) {
  const std::string text = readFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999 (fuzzing)
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    auto pos = what.find("] ");
    throw Error(path.string(), "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

}  // namespace emnav
