#include "assets/zip_models.h"

#include "assets/importer.h"
#include "assets/zip_archive.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <initializer_list>
#include <sstream>

namespace emnav::assets {
namespace {

namespace fs = std::filesystem;

// Writes an OBJ entry and what it needs, the material libraries it names and their texture
// maps (entries beside it), under `dest` with their names: not the whole folder around it (the
// catalog's holds 188 files, 4 MB). Returns the OBJ's path.
fs::path extractObj(const ZipArchive& zip, const std::string& entry, const fs::path& dest) {
  const auto slash = entry.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : entry.substr(0, slash + 1);
  // The names after `key` on the lines of `text` that start with one of `keys` (the last word:
  // texture maps may carry options before the file name).
  auto named = [](const std::string& text, std::initializer_list<const char*> keys) {
    std::vector<std::string> names;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string key, word, last;
      words >> key;
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) continue;
      while (words >> word) last = word;
      if (!last.empty()) names.push_back(last);
    }
    return names;
  };
  fs::path obj = dest / entry.substr(dir.size());
  if (obj.extension().empty()) obj += ".obj";  // .sh3d content entries ("0", "12") are OBJ text
  fs::create_directories(dest);
  zip.extract(entry, obj);
  for (const auto& mtl : named(zip.read(entry), {"mtllib"})) {
    if (!zip.has(dir + mtl)) continue;  // the importer reports a missing library
    zip.extract(dir + mtl, dest / mtl);
    for (const auto& tex : named(zip.read(dir + mtl), {"map_Kd", "map_Ka", "map_Ks", "map_d", "map_bump", "bump"}))
      if (zip.has(dir + tex) && !fs::exists(dest / tex)) zip.extract(dir + tex, dest / tex);
  }
  return obj;
}

}  // namespace

Eigen::Affine3f fitModelToBox(const Scene& model, const std::array<float, 9>& rotation, const Vec3& size,
                              bool mirrored) {
  Eigen::Matrix3f R;
  R << rotation[0], rotation[1], rotation[2], rotation[3], rotation[4], rotation[5], rotation[6], rotation[7],
      rotation[8];
  Aabb box;
  for (const Vec3& v : model.positions) box.extend(R * v);
  const Vec3 have = box.size();
  Vec3 s;
  for (int k = 0; k < 3; ++k) s[k] = have[k] > 1e-6f ? size[k] / have[k] : 1.0f;
  if (mirrored) s.x() = -s.x();
  Eigen::Affine3f turn = Eigen::Affine3f::Identity();
  turn.linear() = R;  // (Transform * Matrix3f would be a plain matrix product in Eigen)
  return Eigen::Translation3f(0, size.y() / 2, 0) * Eigen::Scaling(s) * Eigen::Translation3f(-box.center()) * turn;
}

ZipModels::ZipModels(std::vector<const ZipArchive*> archives) {
  for (const ZipArchive* a : archives)
    if (a) archives_.push_back(a);
  static std::atomic<int> counter{0};  // several sets in one process: each its own folder
  tmp_ = fs::temp_directory_path() / ("emnav_models_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::create_directories(tmp_);
}

ZipModels::~ZipModels() {
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

std::shared_ptr<const Scene> ZipModels::get(const std::string& model, std::string& why) {
  std::string entry = model;
  while (!entry.empty() && entry.front() == '/') entry.erase(0, 1);
  std::lock_guard<std::mutex> lock(mu_);
  auto it = cache_.find(entry);
  if (it != cache_.end()) {
    why = it->second.second;
    return it->second.first;
  }
  std::shared_ptr<const Scene> scene;
  const ZipArchive* zip = nullptr;
  for (const ZipArchive* a : archives_)
    if (!zip && a->has(entry)) zip = a;
  if (entry.empty()) {
    why = "the piece names no model";
  } else if (!zip) {
    why = "model " + entry + " is in none of";
    for (const ZipArchive* a : archives_) why += " " + a->path().string();
    if (archives_.empty()) why += " the archives (no catalog jar found)";
  } else {
    try {
      // One folder per model: two models' libraries may share a name.
      const fs::path file = extractObj(*zip, entry, tmp_ / std::to_string(cache_.size()));
      ImportOptions io;
      io.up = "z";  // keep the model's own frame: the caller's transform does the rest
      io.load_sidecar = false;
      io.log_warnings = false;
      std::vector<std::string> ignored;  // unit guesses mean nothing for a model fitted to its box
      scene = std::make_shared<const Scene>(loadScene(file, io, &ignored));
    } catch (const std::exception& e) {
      why = e.what();
    }
  }
  cache_[entry] = {scene, why};
  return scene;
}

}  // namespace emnav::assets
