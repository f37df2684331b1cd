// Read-only access to the entries of a zip file (minizip): Sweet Home 3D's .sh3d files and
// the furniture catalog inside its jar.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace emnav::assets {

class ZipArchive {
 public:
  // Throws emnav::Error("FILE: not a zip archive (...)") for a missing or corrupt file.
  explicit ZipArchive(const std::filesystem::path& path);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& entries() const { return entries_; }
  bool has(const std::string& entry) const;
  // The entry's bytes; throws emnav::Error naming the archive and the entry when it is missing
  // or its data is corrupt (a CRC mismatch, a truncated archive).
  std::string read(const std::string& entry) const;
  // Reads the entry through, checking its CRC, without keeping its bytes; throws like read().
  void verify(const std::string& entry) const;
  // Writes the entry's bytes to `dest` (throws emnav::Error naming the file it cannot write).
  void extract(const std::string& entry, const std::filesystem::path& dest) const;

 private:
  std::filesystem::path path_;
  void* zip_ = nullptr;  // unzFile
  std::vector<std::string> entries_;

  template <class Sink>
  void stream(const std::string& entry, Sink&& sink) const;
};

}  // namespace emnav::assets
