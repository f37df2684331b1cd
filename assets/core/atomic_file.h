// Atomic output: write to a temporary name next to the target, rename on commit, remove
// on destruction if never committed. Nothing half-written is left behind.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace emnav {

class AtomicPath {
 public:
  explicit AtomicPath(std::filesystem::path target);
  ~AtomicPath();  // removes the temporary if commit() was not called
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  const std::filesystem::path& tmp() const { return tmp_; }  // write here (file or directory)
  const std::filesystem::path& target() const { return target_; }
  void commit();  // rename tmp -> target (replacing an existing target)

 private:
  std::filesystem::path target_;
  std::filesystem::path tmp_;
  bool committed_ = false;
};

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);
void writeJsonAtomic(const std::filesystem::path& path, const nlohmann::json& j, int indent = 2);
// Reads a whole file; throws emnav::Error("PATH: cannot read ...") on failure.
std::string readFile(const std::filesystem::path& path);
// Parses a JSON file; throws emnav::Error naming the file and the parse position on failure.
nlohmann::json readJson(const std::filesystem::path& path);

}  // namespace emnav
