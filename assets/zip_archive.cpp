#include "assets/zip_archive.h"

#include "assets/core/error.h"

#include <unzip.h>

#include <algorithm>
#include <fstream>

namespace emnav::assets {

ZipArchive::ZipArchive(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path.string(), "no such file");
  zip_ = unzOpen64(path.c_str());
  if (!zip_) throw Error(path.string(), "not a zip archive (corrupt or truncated)");
  for (int rc = unzGoToFirstFile(zip_); rc == UNZ_OK; rc = unzGoToNextFile(zip_)) {
    char name[4096];
    unz_file_info64 info;
    if (unzGetCurrentFileInfo64(zip_, &info, name, sizeof(name), nullptr, 0, nullptr, 0) != UNZ_OK) {
      unzClose(zip_);
      throw Error(path.string(), "corrupt zip directory");
    }
    // minizip does not terminate a name that fills the buffer (an overread, found by
    // fuzz_checkpoint): the name's length comes from the directory.
    if (info.size_filename >= sizeof(name)) {
      unzClose(zip_);
      throw Error(path.string(),
                  "corrupt zip directory (an entry name of " + std::to_string(info.size_filename) + " bytes)");
    }
    entries_.emplace_back(name, std::size_t(info.size_filename));
  }
  std::sort(entries_.begin(), entries_.end());
}

ZipArchive::~ZipArchive() {
  if (zip_) unzClose(zip_);
}

bool ZipArchive::has(const std::string& entry) const {
  return std::binary_search(entries_.begin(), entries_.end(), entry);
}

template <class Sink>
void ZipArchive::stream(const std::string& entry, Sink&& sink) const {
  const std::string where = path_.string() + ": entry " + entry;
  if (!has(entry) || unzLocateFile(zip_, entry.c_str(), 1) != UNZ_OK) throw Error(where, "not in the archive");
  if (unzOpenCurrentFile(zip_) != UNZ_OK) throw Error(where, "cannot be opened (corrupt or encrypted)");
  char buf[1 << 16];
  int n = 0;
  while ((n = unzReadCurrentFile(zip_, buf, sizeof(buf))) > 0) sink(buf, std::size_t(n));
  const int close_rc = unzCloseCurrentFile(zip_);  // UNZ_CRCERROR when the data is damaged
  if (n < 0 || close_rc != UNZ_OK) throw Error(where, "corrupt data (CRC mismatch or truncated archive)");
}

std::string ZipArchive::read(const std::string& entry) const {
  std::string data;
  stream(entry, [&](const char* p, std::size_t n) { data.append(p, n); });
  return data;
}

void ZipArchive::verify(const std::string& entry) const {
  stream(entry, [](const char*, std::size_t) {});
}

void ZipArchive::extract(const std::string& entry, const std::filesystem::path& dest) const {
  const std::string data = read(entry);
  std::filesystem::create_directories(dest.parent_path());
  std::ofstream out(dest, std::ios::binary);
  out.write(data.data(), std::streamsize(data.size()));
  if (!out) throw Error(dest.string(), "cannot write");
}

}  // namespace emnav::assets
