#include "assets/gltf_writer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <limits>

namespace emnav::assets {
using nlohmann::json;

namespace {

constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class Bin {
 public:
  // Appends 4-byte aligned data; returns the buffer view index.
  int view(const void* data, std::size_t bytes, int target, json& views) {
    while (buf_.size() % 4) buf_.push_back('\0');
    json v = {{"buffer", 0}, {"byteOffset", buf_.size()}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    buf_.append(static_cast<const char*>(data), bytes);
    views.push_back(std::move(v));
    return int(views.size()) - 1;
  }
  std::string& bytes() { return buf_; }

 private:
  std::string buf_;
};

void appendU32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

}  // namespace

std::vector<std::pair<std::string, std::string>> writeGltf(const std::string& file_name, const std::string& stem,
                                                           bool binary, const std::vector<ExportNode>& nodes,
                                                           const std::vector<ExportMesh>& meshes,
                                                           const std::vector<ExportMaterial>& materials,
                                                           const std::vector<std::string>& pngs) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back(file_name, std::string());
  std::size_t reserve = 0;
  for (const auto& m : meshes)
    reserve += 4 * (m.positions.size() * 2 + m.uvs.size() + m.colors.size() + m.indices.size()) + 16;
  for (const auto& p : pngs) reserve += p.size() + 4;
  Bin bin;
  bin.bytes().reserve(reserve);
  json views = json::array(), accessors = json::array();

  json gmeshes = json::array();
  std::vector<int> mesh_of_node(nodes.size(), -1);
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    json prims = json::array();
    for (int mi : nodes[n].meshes) {
      const ExportMesh& m = meshes[std::size_t(mi)];
      const std::size_t nv = m.positions.size() / 3;
      if (nv == 0 || m.indices.empty()) continue;
      float lo[3], hi[3];
      std::fill(lo, lo + 3, std::numeric_limits<float>::infinity());
      std::fill(hi, hi + 3, -std::numeric_limits<float>::infinity());
      for (std::size_t v = 0; v < nv; ++v)
        for (int k = 0; k < 3; ++k)
          lo[k] = std::min(lo[k], m.positions[3 * v + k]), hi[k] = std::max(hi[k], m.positions[3 * v + k]);
      json attrs;
      accessors.push_back({{"bufferView", bin.view(m.positions.data(), m.positions.size() * 4, kArrayBuffer, views)},
                           {"componentType", kFloat},
                           {"count", nv},
                           {"type", "VEC3"},
                           {"min", {lo[0], lo[1], lo[2]}},
                           {"max", {hi[0], hi[1], hi[2]}}});
      attrs["POSITION"] = accessors.size() - 1;
      if (m.normals.size() == m.positions.size()) {
        accessors.push_back({{"bufferView", bin.view(m.normals.data(), m.normals.size() * 4, kArrayBuffer, views)},
                             {"componentType", kFloat},
                             {"count", nv},
                             {"type", "VEC3"}});
        attrs["NORMAL"] = accessors.size() - 1;
      }
      if (m.uvs.size() == 2 * nv) {
        // glTF's texture origin is the top-left corner: v' = 1 - v.
        std::vector<float> uv(m.uvs);
        for (std::size_t v = 0; v < nv; ++v) uv[2 * v + 1] = 1.0f - uv[2 * v + 1];
        accessors.push_back({{"bufferView", bin.view(uv.data(), uv.size() * 4, kArrayBuffer, views)},
                             {"componentType", kFloat},
                             {"count", nv},
                             {"type", "VEC2"}});
        attrs["TEXCOORD_0"] = accessors.size() - 1;
      }
      if (m.colors.size() == 3 * nv) {
        accessors.push_back({{"bufferView", bin.view(m.colors.data(), m.colors.size() * 4, kArrayBuffer, views)},
                             {"componentType", kFloat},
                             {"count", nv},
                             {"type", "VEC3"}});
        attrs["COLOR_0"] = accessors.size() - 1;
      }
      accessors.push_back({{"bufferView", bin.view(m.indices.data(), m.indices.size() * 4, kElementArrayBuffer, views)},
                           {"componentType", kUint},
                           {"count", m.indices.size()},
                           {"type", "SCALAR"}});
      prims.push_back(
          {{"attributes", attrs}, {"indices", accessors.size() - 1}, {"material", m.material}, {"mode", 4}});
    }
    if (prims.empty()) continue;
    gmeshes.push_back({{"name", nodes[n].name}, {"primitives", std::move(prims)}});
    mesh_of_node[n] = int(gmeshes.size()) - 1;
  }

  json gnodes = json::array();
  json children = json::array();
  gnodes.push_back({{"name", "emnav_scene"}});
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    json node = {{"name", nodes[n].name}};
    if (mesh_of_node[n] >= 0) node["mesh"] = mesh_of_node[n];
    gnodes.push_back(std::move(node));
    children.push_back(gnodes.size() - 1);
  }
  if (!children.empty()) gnodes[0]["children"] = std::move(children);

  json images = json::array(), textures = json::array();
  for (std::size_t i = 0; i < pngs.size(); ++i) {
    if (binary) {
      images.push_back({{"bufferView", bin.view(pngs[i].data(), pngs[i].size(), 0, views)}, {"mimeType", "image/png"}});
    } else {
      const std::string name = stem + "_texture_" + std::to_string(i) + ".png";
      images.push_back({{"uri", name}});
      files.emplace_back(name, pngs[i]);
    }
    textures.push_back({{"source", i}, {"sampler", 0}});
  }
  json gmats = json::array();
  for (const auto& m : materials) {
    json pbr = {{"baseColorFactor", {m.diffuse.x(), m.diffuse.y(), m.diffuse.z(), 1.0}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 1.0}};
    if (m.texture >= 0 && std::size_t(m.texture) < pngs.size()) pbr["baseColorTexture"] = {{"index", m.texture}};
    // Rooms are seen from inside and furniture from all sides: no back-face culling.
    gmats.push_back({{"name", m.name}, {"pbrMetallicRoughness", pbr}, {"doubleSided", true}});
  }

  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "emnav"}};
  j["scene"] = 0;
  j["scenes"] = json::array({{{"nodes", {0}}}});
  j["nodes"] = std::move(gnodes);
  j["meshes"] = std::move(gmeshes);
  j["materials"] = std::move(gmats);
  if (!pngs.empty()) {
    j["images"] = std::move(images);
    j["textures"] = std::move(textures);
    j["samplers"] = json::array({{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}});
  }
  j["accessors"] = std::move(accessors);
  j["bufferViews"] = std::move(views);
  std::string& data = bin.bytes();
  while (data.size() % 4) data.push_back('\0');
  json buffer = {{"byteLength", data.size()}};
  if (!binary) {
    buffer["uri"] = stem + ".bin";
  }
  j["buffers"] = json::array({buffer});

  std::string text = j.dump();
  if (binary) {
    while (text.size() % 4) text.push_back(' ');
    std::string& out = files[0].second;
    out.reserve(28 + text.size() + data.size());
    out.append("glTF", 4);
    appendU32(out, 2);
    appendU32(out, std::uint32_t(12 + 8 + text.size() + 8 + data.size()));
    appendU32(out, std::uint32_t(text.size()));
    out.append("JSON", 4);
    out += text;
    appendU32(out, std::uint32_t(data.size()));
    out.append("BIN\0", 4);
    out += data;
  } else {
    files[0].second = std::move(text);
    files.emplace_back(stem + ".bin", std::move(data));
  }
  return files;
}

}  // namespace emnav::assets
