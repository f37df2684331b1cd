#include "agent/formats/checkpoint_file.h"

#include "assets/core/error.h"
#include "assets/zip_archive.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

namespace emnav::agent {
namespace {

// The zip's end record: "PK\5\6", 16 bytes of counts and offsets, a 2-byte comment length.
constexpr std::size_t kEndRecord = 22;
constexpr const char* kSealPrefix = "emnav crc32 ";
constexpr std::size_t kSealLength = 20;  // the prefix and 8 hex digits

std::uint32_t crcOf(const char* data, std::size_t n, std::uint32_t crc = 0) {
  while (n > 0) {  // zlib's length is a uInt
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(data), chunk));
    data += chunk, n -= chunk;
  }
  return crc;
}

std::string hex8(std::uint32_t v) {
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

// Checks the seal when the file ends with one; false when it has none.
bool checkSeal(const std::filesystem::path& path, const std::function<void(const std::string&)>& fail) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < std::streamoff(kEndRecord + kSealLength)) return false;
  std::string seal(kSealLength, '\0');
  in.seekg(size - std::streamoff(kSealLength));
  in.read(seal.data(), std::streamsize(kSealLength));
  if (!in || seal.compare(0, std::strlen(kSealPrefix), kSealPrefix) != 0) return false;
  in.seekg(0);
  std::uint32_t crc = 0;
  std::string buf(1 << 20, '\0');
  for (std::streamoff left = size - std::streamoff(kSealLength); left > 0;) {
    const auto n = std::streamsize(std::min<std::streamoff>(left, std::streamoff(buf.size())));
    if (!in.read(buf.data(), n)) fail("cannot be read through");
    crc = crcOf(buf.data(), std::size_t(n), crc);
    left -= n;
  }
  if (seal.substr(std::strlen(kSealPrefix)) != hex8(crc)) fail("checksum mismatch (the file is damaged)");
  return true;
}

}  // namespace

std::string sealTorchArchive(std::string zip) {
  const std::size_t n = zip.size();
  if (n < kEndRecord || zip.compare(n - kEndRecord, 4, "PK\x05\x06") != 0 || zip[n - 2] != 0 || zip[n - 1] != 0)
    throw Error("sealTorchArchive: the archive does not end with an empty zip comment");
  zip[n - 2] = char(kSealLength & 0xff), zip[n - 1] = char(kSealLength >> 8);
  return zip + kSealPrefix + hex8(crcOf(zip.data(), zip.size()));
}

void checkTorchArchive(const std::filesystem::path& path, const std::string& what) {
  const std::string file = path.string();
  const auto fail = [&](const std::string& why) { throw Error(file, "not an emnav " + what + ": " + why); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(file, "no such file (" + what + ")");
  const bool sealed = checkSeal(path, fail);
  std::unique_ptr<assets::ZipArchive> zip;
  try {
    zip = std::make_unique<assets::ZipArchive>(path);
  } catch (const Error&) {
    fail("not a zip archive (corrupt or truncated)");
  }
  const auto& entries = zip->entries();
  if (entries.empty()) fail("the archive is empty");
  // LibTorch takes the first entry's folder as the archive's and looks every record up there.
  const std::size_t slash = entries.front().find('/');
  if (slash == std::string::npos || slash == 0) fail("entry '" + entries.front() + "' is not in a folder");
  const std::string folder = entries.front().substr(0, slash + 1);
  for (const auto& e : entries)
    if (e.compare(0, folder.size(), folder) != 0) fail("entry '" + e + "' is outside the folder '" + folder + "'");
  for (const char* record : {"data.pkl", "version", "constants.pkl"})
    if (!zip->has(folder + record)) fail(std::string("no record '") + record + "'");
  // LibTorch parses `version` with std::stoull, which throws std::invalid_argument on garbage.
  std::string version = zip->read(folder + "version");
  while (!version.empty() && std::isspace(static_cast<unsigned char>(version.back()))) version.pop_back();
  if (version.empty() || version.size() > 3 ||
      !std::all_of(version.begin(), version.end(), [](unsigned char c) { return std::isdigit(c); }))
    fail("record 'version' is not a small integer");
  // A matching seal already covers every byte: the entries' own CRCs are read through only in
  // a file without one, instead of reading a sealed file (100 MB at paper size) twice.
  if (sealed) return;
  for (const auto& e : entries) {
    try {
      zip->verify(e);
    } catch (const Error&) {
      fail("entry '" + e + "' is damaged (CRC mismatch or truncated)");
    }
  }
}

}  // namespace emnav::agent
