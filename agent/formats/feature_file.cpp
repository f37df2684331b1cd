#include "agent/formats/feature_file.h"

#include "agent/formats/env_interface.h"
#include "agent/formats/tensor_file.h"
#include "assets/core/error.h"

#include <sys/mman.h>

namespace emnav::agent {

void writeFeatureFile(const std::filesystem::path& path, int dim,
                      const std::vector<std::pair<std::string, std::string>>& keys, const std::vector<float>& data,
                      const nlohmann::json& extra) {
  if (dim <= 0 || data.size() != keys.size() * kNumViews * std::size_t(dim))
    throw Error(path.string(), "feature data size does not match keys x 36 x dim");
  writeTensorFile(path, "emnav-features", "float32", {keys.size(), std::size_t(kNumViews), std::size_t(dim)}, keys,
                  data.data(), data.size() * sizeof(float), extra);
}

std::shared_ptr<const FeatureFile> FeatureFile::open(const std::filesystem::path& path) {
  auto f = std::make_shared<FeatureFile>();
  f->path_ = path.string();
  auto m = mapTensorFile(path, "emnav-features", "float32", sizeof(float), "feature file");
  if (m.shape.size() != 3 || m.shape[1] != std::size_t(kNumViews) || m.shape[2] == 0)
    throw Error(f->path_, "header: shape must be [N, 36, D]");
  f->dim_ = int(m.shape[2]);
  f->data_ = reinterpret_cast<const float*>(m.data);
  f->index_ = std::move(m.index);
  f->keys_ = std::move(m.keys);
  f->extra_ = std::move(m.extra);
  f->map_ = m.map, f->map_size_ = m.map_size;
  m.release();
  f->self_ = f;
  return f;
}

FeatureFile::~FeatureFile() {
  if (map_) ::munmap(map_, map_size_);
}

const float* FeatureFile::find(const std::string& scan, const std::string& viewpoint) const {
  auto it = index_.find({scan, viewpoint});
  return it == index_.end() ? nullptr : data_ + it->second * kNumViews * std::size_t(dim_);
}

std::shared_ptr<const float> FeatureFile::views(const std::string& scan, const std::string& viewpoint) const {
  const float* p = find(scan, viewpoint);
  if (!p) throw Error(path_, "no features for viewpoint '" + viewpoint + "' of scan '" + scan + "'");
  return std::shared_ptr<const float>(self_.lock(), p);
}

}  // namespace emnav::agent
