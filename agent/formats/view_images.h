// The rendered views themselves, for --finetune-vision (the CNN trained with the policy):
// uint8 RGB [N, 36, H, W, 3] in feature_file.h's container (8-byte header length, JSON header
// with "format": "emnav-view-images", "dtype": "uint8", "shape", "offset", "index", "extra";
// data 64-byte aligned), memory-mapped on open. numpy reads it as the feature file with "u1".
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace emnav::agent {

class ViewImages {
 public:
  // Throws emnav::Error naming the file when the header or size is wrong.
  static std::shared_ptr<const ViewImages> open(const std::filesystem::path& path);
  ~ViewImages();
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return keys_.size(); }
  // [36 * H * W * 3] bytes of one viewpoint sharing ownership of the mapping; throws
  // emnav::Error when absent.
  std::shared_ptr<const std::uint8_t> views(const std::string& scan, const std::string& viewpoint) const;
  const std::vector<std::pair<std::string, std::string>>& index() const { return keys_; }

  ViewImages() = default;  // use open()

 private:
  std::string path_;
  int width_ = 0, height_ = 0;
  void* map_ = nullptr;
  std::size_t map_size_ = 0;
  const std::uint8_t* data_ = nullptr;
  std::map<std::pair<std::string, std::string>, std::size_t> index_;
  std::vector<std::pair<std::string, std::string>> keys_;
  std::weak_ptr<const ViewImages> self_;
};

// Writes the whole file atomically; `data` is keys.size() * 36 * height * width * 3 bytes.
void writeViewImages(const std::filesystem::path& path, int width, int height,
                     const std::vector<std::pair<std::string, std::string>>& keys,
                     const std::vector<std::uint8_t>& data, const nlohmann::json& extra = nlohmann::json::object());

}  // namespace emnav::agent
