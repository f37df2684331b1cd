#include "assets/ply_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace emnav::assets {

std::string writePly(const std::vector<ExportMesh>& meshes, const std::vector<ExportMaterial>& materials,
                     const std::string& comment) {
  std::size_t nv = 0, nf = 0;
  for (const auto& m : meshes) nv += m.positions.size() / 3, nf += m.indices.size() / 3;
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment " + comment + "\nelement vertex " +
                    std::to_string(nv) +
                    "\nproperty float x\nproperty float y\nproperty float z"
                    "\nproperty float nx\nproperty float ny\nproperty float nz"
                    "\nproperty float s\nproperty float t"
                    "\nproperty uchar red\nproperty uchar green\nproperty uchar blue"
                    "\nelement face " +
                    std::to_string(nf) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const std::size_t header = out.size();
  out.resize(header + nv * 35 + nf * 13);
  char* p = out.data() + header;
  auto put = [&p](const void* v, std::size_t n) {
    std::memcpy(p, v, n);
    p += n;
  };
  for (const auto& m : meshes) {
    const Vec3 d = materials[std::size_t(m.material)].diffuse;
    const unsigned char rgb[3] = {static_cast<unsigned char>(std::lround(std::clamp(d.x(), 0.f, 1.f) * 255)),
                                  static_cast<unsigned char>(std::lround(std::clamp(d.y(), 0.f, 1.f) * 255)),
                                  static_cast<unsigned char>(std::lround(std::clamp(d.z(), 0.f, 1.f) * 255))};
    const std::size_t n = m.positions.size() / 3;
    for (std::size_t v = 0; v < n; ++v) {
      put(&m.positions[3 * v], 12);
      put(&m.normals[3 * v], 12);
      put(&m.uvs[2 * v], 8);
      put(rgb, 3);
    }
  }
  std::uint32_t base = 0;
  for (const auto& m : meshes) {
    for (std::size_t f = 0; f + 2 < m.indices.size(); f += 3) {
      const unsigned char three = 3;
      put(&three, 1);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t i = std::int32_t(base + m.indices[f + std::size_t(k)]);
        put(&i, 4);
      }
    }
    base += std::uint32_t(m.positions.size() / 3);
  }
  return out;
}

}  // namespace emnav::assets
