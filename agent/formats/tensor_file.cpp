#include "agent/formats/tensor_file.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace emnav::agent {

void writeTensorFile(const std::filesystem::path& path, const std::string& format, const std::string& dtype,
                     const std::vector<std::size_t>& shape, const std::vector<ViewpointKey>& keys, const void* data,
                     std::size_t bytes, const nlohmann::json& extra) {
  if (shape.empty() || shape[0] != keys.size()) throw Error(path.string(), "shape and keys disagree");
  nlohmann::json h;
  h["format"] = format;
  h["version"] = 1;
  h["dtype"] = dtype;
  h["shape"] = shape;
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
  std::string out(offset + bytes, '\0');
  const std::uint64_t n = header.size();
  std::memcpy(out.data(), &n, 8);  // x86-64: little-endian
  std::memcpy(out.data() + 8, header.data(), header.size());
  if (bytes) std::memcpy(out.data() + offset, data, bytes);
  writeFileAtomic(path, out);
}

MappedTensorFile::MappedTensorFile(MappedTensorFile&& o) noexcept
    : map(o.map),
      map_size(o.map_size),
      data(o.data),
      shape(std::move(o.shape)),
      keys(std::move(o.keys)),
      index(std::move(o.index)),
      extra(std::move(o.extra)) {
  o.map = nullptr;
}

MappedTensorFile::~MappedTensorFile() {
  if (map) ::munmap(map, map_size);
}

MappedTensorFile mapTensorFile(const std::filesystem::path& path, const std::string& format, const std::string& dtype,
                               std::size_t element_size, const std::string& what) {
  const std::string file = path.string();
  MappedTensorFile f;
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error(file, "cannot open " + what + ": " + std::strerror(errno));
  struct stat st {};
  ::fstat(fd, &st);
  f.map_size = std::size_t(st.st_size);
  if (f.map_size < 8) {
    ::close(fd);
    throw Error(file, "not an emnav " + what + " (too short)");
  }
  void* m = ::mmap(nullptr, f.map_size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) throw Error(file, "cannot map " + what + ": " + std::strerror(errno));
  f.map = m;
  const char* bytes = static_cast<const char*>(f.map);
  std::uint64_t n = 0;
  std::memcpy(&n, bytes, 8);
  if (n > f.map_size - 8) throw Error(file, "not an emnav " + what + " (header length out of range)");
  try {
    const auto h = nlohmann::json::parse(std::string(bytes + 8, n));
    if (!h.is_object() || h.value("format", "") != format) throw Error(file, "not an emnav " + what);
    if (h.value("dtype", "") != dtype) throw Error(file, "header: dtype must be " + dtype);
    f.shape = h.at("shape").get<std::vector<std::size_t>>();
    if (f.shape.empty()) throw Error(file, "header: empty shape");
    std::size_t count = 1;
    for (std::size_t s : f.shape) count *= s;
    const auto offset = h.at("offset").get<std::size_t>();
    if (offset % element_size || offset < 8 + n || offset + count * element_size != f.map_size)
      throw Error(file, "file size does not match the header's shape and offset");
    f.data = bytes + offset;
    const auto& index = h.at("index");
    if (!index.is_array() || index.size() != f.shape[0]) throw Error(file, "header: index and shape disagree");
    for (std::size_t i = 0; i < index.size(); ++i) {
      ViewpointKey key(index[i].at(0).get<std::string>(), index[i].at(1).get<std::string>());
      if (!f.index.emplace(key, i).second) throw Error(file, "header: duplicate entry " + key.first + "/" + key.second);
      f.keys.push_back(std::move(key));
    }
    if (h.contains("extra")) f.extra = h["extra"];
  } catch (const nlohmann::json::exception& e) {
    throw Error(file, std::string("bad header: ") + e.what());
  }
  return f;
}

}  // namespace emnav::agent
