// OBJ models inside zip archives (a Sweet Home 3D home, the catalog jar, .sh3f furniture
// libraries), each extracted with its material libraries and textures into a temporary folder
// and loaded once, in the model's own frame. Thread-safe: the generator furnishes houses in
// parallel from one set of loaded models.
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace emnav::assets {

class ZipArchive;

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
