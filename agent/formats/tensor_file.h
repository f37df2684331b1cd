// The container shared by feature_file.h and view_images.h: one array keyed by (scan,
// viewpoint) rows, loadable with one mmap and readable by numpy. Layout (little-endian):
//   bytes 0..7   uint64 n: length of the JSON header
//   bytes 8..8+n JSON header, space-padded so the data starts at a multiple of 64:
//     {"format": ..., "version": 1, "dtype": ..., "shape": [N, ...], "offset": <data start>,
//      "index": [["scan", "viewpoint"], ...], "extra": {...}}
//   offset..     the array, C order
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace emnav::agent {

using ViewpointKey = std::pair<std::string, std::string>;  // (scan, viewpoint)

// Writes header + `bytes` bytes of data atomically; shape[0] must be keys.size().
void writeTensorFile(const std::filesystem::path& path, const std::string& format, const std::string& dtype,
                     const std::vector<std::size_t>& shape, const std::vector<ViewpointKey>& keys, const void* data,
                     std::size_t bytes, const nlohmann::json& extra);

// A mapped file whose header has been checked (format, dtype, size = offset + prod(shape) *
// element_size, index length = shape[0], no duplicate keys). Move-only; unmaps on destruction
// unless release() handed the mapping to its new owner.
struct MappedTensorFile {
  void* map = nullptr;
  std::size_t map_size = 0;
  const char* data = nullptr;  // at the header's offset
  std::vector<std::size_t> shape;
  std::vector<ViewpointKey> keys;
  std::map<ViewpointKey, std::size_t> index;  // key -> row
  nlohmann::json extra = nlohmann::json::object();

  MappedTensorFile() = default;
  MappedTensorFile(MappedTensorFile&& o) noexcept;
  MappedTensorFile& operator=(MappedTensorFile&&) = delete;
  MappedTensorFile(const MappedTensorFile&) = delete;
  ~MappedTensorFile();
  void release() { map = nullptr; }
};

// Throws emnav::Error naming the file ("not an emnav <what>", "file size does not match ...").
MappedTensorFile mapTensorFile(const std::filesystem::path& path, const std::string& format, const std::string& dtype,
                               std::size_t element_size, const std::string& what);

}  // namespace emnav::agent
