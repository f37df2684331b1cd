#include "assets/core/atomic_file.h"

#include "assets/core/error.h"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <atomic>
#include <fstream>
#include <sstream>

namespace emnav {
namespace fs = std::filesystem;

namespace {
std::string uniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  return ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}
}  // namespace

AtomicPath::AtomicPath(fs::path target) : target_(std::move(target)) {
  tmp_ = target_;
  tmp_ += uniqueSuffix();
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path());
}

AtomicPath::~AtomicPath() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicPath::commit() {
  std::error_code ec;
  if (fs::is_directory(target_) && fs::is_directory(tmp_)) fs::remove_all(target_, ec);
  fs::rename(tmp_, target_, ec);
  if (ec) throw Error(target_.string(), "cannot write: " + ec.message());
  committed_ = true;
}

void writeFileAtomic(const fs::path& path, std::string_view bytes) {
  AtomicPath out(path);
  {
    std::ofstream f(out.tmp(), std::ios::binary);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) throw Error(path.string(), "cannot write file");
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
