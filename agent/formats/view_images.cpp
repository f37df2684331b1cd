#include "agent/formats/view_images.h"

#include "agent/formats/env_interface.h"
#include "agent/formats/tensor_file.h"
#include "assets/core/error.h"

#include <sys/mman.h>

namespace emnav::agent {
namespace {
constexpr const char* kFormat = "emnav-view-images";
}

void writeViewImages(const std::filesystem::path& path, int width, int height,
                     const std::vector<std::pair<std::string, std::string>>& keys,
                     const std::vector<std::uint8_t>& data, const nlohmann::json& extra) {
  if (width <= 0 || height <= 0) throw Error(path.string(), "view images need a positive width and height");
  const std::size_t per_row = std::size_t(kNumViews) * std::size_t(height) * std::size_t(width) * 3;
  if (data.size() != keys.size() * per_row)
    throw Error(path.string(), "view image data size does not match keys x 36 x height x width x 3");
  writeTensorFile(path, kFormat, "uint8",
                  {keys.size(), std::size_t(kNumViews), std::size_t(height), std::size_t(width), 3}, keys, data.data(),
                  data.size(), extra);
}

std::shared_ptr<const ViewImages> ViewImages::open(const std::filesystem::path& path) {
  auto f = std::make_shared<ViewImages>();
  f->path_ = path.string();
  auto m = mapTensorFile(path, kFormat, "uint8", 1, "view image file");
  const auto& s = m.shape;
  if (s.size() != 5 || s[1] != std::size_t(kNumViews) || s[2] == 0 || s[3] == 0 || s[4] != 3)
    throw Error(f->path_, "header: shape must be [N, 36, H, W, 3]");
  f->height_ = int(s[2]), f->width_ = int(s[3]);
  f->data_ = reinterpret_cast<const std::uint8_t*>(m.data);
  f->index_ = std::move(m.index);
  f->keys_ = std::move(m.keys);
  f->map_ = m.map, f->map_size_ = m.map_size;
  m.release();
  f->self_ = f;
  return f;
}

ViewImages::~ViewImages() {
  if (map_) ::munmap(map_, map_size_);
}

std::shared_ptr<const std::uint8_t> ViewImages::views(const std::string& scan, const std::string& viewpoint) const {
  auto it = index_.find({scan, viewpoint});
  if (it == index_.end()) throw Error(path_, "no view images for viewpoint '" + viewpoint + "' of scan '" + scan + "'");
  const std::size_t per_row = std::size_t(kNumViews) * std::size_t(height_) * std::size_t(width_) * 3;
  return std::shared_ptr<const std::uint8_t>(self_.lock(), data_ + it->second * per_row);
}

}  // namespace emnav::agent
