// Atomic output: write to a temporary name next to the target (TARGET.tmp.PID.N), rename on
// commit (a folder replacing a folder: swapped in one step, RENAME_EXCHANGE), remove on
// destruction if never committed. Nothing half-written is left behind under the target's name;
// what a killed process left under a temporary name goes when the target is next written.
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

// Throws emnav::Error naming `shown` (default: path) and the reason (e.g. "No space left on
// device") when the bytes cannot be written; `shown` is for staging copies of a final file.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes,
                     const std::filesystem::path& shown = {});
void writeJsonAtomic(const std::filesystem::path& path, const nlohmann::json& j, int indent = 2);
// The path a user knows: each component's temporary suffix (".tmp.PID.N") taken off, so that an
// error inside a folder being staged names the folder's final place.
std::filesystem::path finalPath(const std::filesystem::path& p);
// Reads a whole file; throws emnav::Error("PATH: cannot read ...") on failure.
std::string readFile(const std::filesystem::path& path);
// Parses a JSON file; throws emnav::Error naming the file and the parse position on failure.
nlohmann::json readJson(const std::filesystem::path& path);

}  // namespace emnav
