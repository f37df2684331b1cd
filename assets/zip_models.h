// OBJ models inside zip archives (a Sweet Home 3D home, the catalog jar, .sh3f furniture
// libraries), each extracted with its material libraries and textures into a temporary folder
// and loaded once, in the model's own frame. Thread-safe: the generator furnishes houses in
// parallel from one set of loaded models.
#pragma once

#include "assets/scene.h"

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace emnav::assets {

class ZipArchive;

// The transform that fits a catalog model into a piece's box, in Sweet Home 3D's frame (y up,
// the front towards +z): turned by `rotation` (row-major, the catalog's modelRotation), its
// bounding box scaled to `size` (width, height, depth) with the bottom centre at the origin,
// mirrored in x when asked.
Eigen::Affine3f fitModelToBox(const Scene& model, const std::array<float, 9>& rotation, const Vec3& size,
                              bool mirrored = false);

class ZipModels {
 public:
  // The archives a model is looked up in, in this order (null entries are skipped).
  explicit ZipModels(std::vector<const ZipArchive*> archives);
  ~ZipModels();
  ZipModels(const ZipModels&) = delete;
  ZipModels& operator=(const ZipModels&) = delete;

  // The model's scene, or nullptr with `why` set (not in any archive, or unreadable).
  std::shared_ptr<const Scene> get(const std::string& entry, std::string& why);

 private:
  std::vector<const ZipArchive*> archives_;
  std::filesystem::path tmp_;
  std::mutex mu_;
  std::map<std::string, std::pair<std::shared_ptr<const Scene>, std::string>> cache_;
};

}  // namespace emnav::assets
