#include "agent/feature_file.h"

#include "agent/env_interface.h"
#include "assets/atomic_file.h"
#include "assets/error.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>

namespace emnav::agent {

void writeFeatureFile(const std::filesystem::path& path, int dim,
                      const std::vector<std::pair<std::string, std::string>>& keys, const std::vector<float>& data,
                      const nlohmann::json& extra) {
  if (dim <= 0 || data.size() != keys.size() * kNumViews * std::size_t(dim))
    throw Error(path.string(), "feature data size does not match keys x 36 x dim");
  nlohmann::json h;
  h["format"] = "emnav-features";
  h["version"] = 1;
  h["dtype"] = "float32";
  h["shape"] = {keys.size(), kNumViews, dim};
  h["index"] = nlohmann::json::array();
  for (const auto& [s, v] : keys) h["index"].push_back({s, v});
  h["extra"] = extra;
  // The offset is part of the header, so size it with a placeholder wide enough, then pad.
  h["offset"] = std::uint64_t(1) << 40;
  const std::size_t base = 8 + h.dump().size();
  const std::size_t offset = (base + 63) / 64 * 64;
  h["offset"] = offset;
  std::string header = h.dump();
  header.resize(offset - 8, ' ');
  std::string bytes(offset + data.size() * sizeof(float), '\0');
  const std::uint64_t n = header.size();
  std::memcpy(bytes.data(), &n, 8);  // x86-64: little-endian
  std::memcpy(bytes.data() + 8, header.data(), header.size());
  std::memcpy(bytes.data() + offset, data.data(), data.size() * sizeof(float));
  writeFileAtomic(path, bytes);
}

std::shared_ptr<const FeatureFile> FeatureFile::open(const std::filesystem::path& path) {
  auto f = std::make_shared<FeatureFile>();
  f->path_ = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error(f->path_, std::string("cannot open feature file: ") + std::strerror(errno));
  struct stat st {};
  ::fstat(fd, &st);
  f->map_size_ = std::size_t(st.st_size);
  if (f->map_size_ < 8) {
    ::close(fd);
    throw Error(f->path_, "not an emnav feature file (too short)");
  }
  f->map_ = ::mmap(nullptr, f->map_size_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (f->map_ == MAP_FAILED) {
    f->map_ = nullptr;
    throw Error(f->path_, std::string("cannot map feature file: ") + std::strerror(errno));
  }
  const char* bytes = static_cast<const char*>(f->map_);
  std::uint64_t n = 0;
  std::memcpy(&n, bytes, 8);
  if (n > f->map_size_ - 8) throw Error(f->path_, "not an emnav feature file (header length out of range)");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(std::string(bytes + 8, n));
    if (h.value("format", "") != "emnav-features") throw Error(f->path_, "not an emnav feature file");
    if (h.value("dtype", "") != "float32") throw Error(f->path_, "header: dtype must be float32");
    const auto shape = h.at("shape").get<std::vector<std::size_t>>();
    if (shape.size() != 3 || shape[1] != std::size_t(kNumViews) || shape[2] == 0)
      throw Error(f->path_, "header: shape must be [N, 36, D]");
    const auto offset = h.at("offset").get<std::size_t>();
    if (offset % 4 || offset + shape[0] * shape[1] * shape[2] * 4 != f->map_size_)
      throw Error(f->path_, "file size does not match the header's shape and offset");
    f->dim_ = int(shape[2]);
    f->data_ = reinterpret_cast<const float*>(bytes + offset);
    const auto& index = h.at("index");
    if (index.size() != shape[0]) throw Error(f->path_, "header: index and shape disagree");
    for (std::size_t i = 0; i < index.size(); ++i) {
      auto key = std::make_pair(index[i].at(0).get<std::string>(), index[i].at(1).get<std::string>());
      if (!f->index_.emplace(key, i).second)
        throw Error(f->path_, "header: duplicate entry " + key.first + "/" + key.second);
      f->keys_.push_back(key);
    }
    if (h.contains("extra")) f->extra_ = h["extra"];
  } catch (const nlohmann::json::exception& e) {
    throw Error(f->path_, std::string("bad header: ") + e.what());
  }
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
