// View features of every (scan, viewpoint): 36 views x D floats each, in one file that loads
// with one mmap and that numpy reads too. Layout (little-endian):
//   bytes 0..7   uint64 n: length of the JSON header
//   bytes 8..8+n JSON header, space-padded so the data starts at a multiple of 64:
//     {"format": "emnav-features", "version": 1, "dtype": "float32",
//      "shape": [N, 36, D], "offset": <data start in bytes>,
//      "index": [["scan", "viewpoint"], ...],   // row i of the data
//      "extra": {...}}                           // producer's notes (CNN, image size, ...)
//   offset..     N * 36 * D float32, C order
// numpy:
//   n = int.from_bytes(f.read(8), "little"); h = json.loads(f.read(n))
//   x = np.memmap(path, "<f4", "r", offset=h["offset"], shape=tuple(h["shape"]))
// The orientation of each view is not stored: it depends on the agent's heading, so the
// environment appends [sin, cos] of the relative heading and elevation when it observes.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace emnav::agent {

class FeatureFile {
 public:
  // Memory-maps the file; throws emnav::Error naming it when the header or size is wrong.
  static std::shared_ptr<const FeatureFile> open(const std::filesystem::path& path);
  ~FeatureFile();

  int dim() const { return dim_; }
  std::size_t size() const { return index_.size(); }
  const nlohmann::json& extra() const { return extra_; }
  // [36 * D] floats of one viewpoint, or nullptr when absent.
  const float* find(const std::string& scan, const std::string& viewpoint) const;
  // Same, but the pointer shares ownership of the mapping; throws emnav::Error when absent.
  std::shared_ptr<const float> views(const std::string& scan, const std::string& viewpoint) const;
  const std::vector<std::pair<std::string, std::string>>& index() const { return keys_; }

  FeatureFile() = default;  // use open()

 private:
  std::string path_;
  int dim_ = 0;
  void* map_ = nullptr;
  std::size_t map_size_ = 0;
  const float* data_ = nullptr;
  std::map<std::pair<std::string, std::string>, std::size_t> index_;
  std::vector<std::pair<std::string, std::string>> keys_;
  nlohmann::json extra_;
  std::weak_ptr<const FeatureFile> self_;
};

// Writes the whole file atomically. `data` is keys.size() * 36 * dim floats in key order.
void writeFeatureFile(const std::filesystem::path& path, int dim,
                      const std::vector<std::pair<std::string, std::string>>& keys, const std::vector<float>& data,
                      const nlohmann::json& extra = nlohmann::json::object());

}  // namespace emnav::agent
