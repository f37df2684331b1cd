#include "assets/exporter.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/gltf_writer.h"
#include "assets/node_names.h"
#include "assets/ply_writer.h"
#include "assets/semantics.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numeric>
#include <unordered_map>

// Declared in stb_image_write.h's implementation part only; libstb.so exports it.
extern "C" unsigned char* stbi_write_png_to_mem(const unsigned char* pixels, int stride_bytes, int x, int y, int n,
                                                int* out_len);

namespace emnav::assets {
namespace fs = std::filesystem;

namespace {

std::string lowerExt(const fs::path& p) {
  std::string e = p.extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::string encodePng(const Texture& t) {
  int len = 0;
  unsigned char* png =
      stbi_write_png_to_mem(t.texels.data(), t.width * t.channels, t.width, t.height, t.channels, &len);
  if (!png) throw Error(t.source, "cannot encode texture as PNG");
  std::string out(reinterpret_cast<const char*>(png), std::size_t(len));
  std::free(png);
  return out;
}

// A vertex of an exported mesh; identical ones are shared.
struct VKey {
  float v[11];  // position, normal, uv, light
  bool operator==(const VKey& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
};
struct VKeyHash {
  std::size_t operator()(const VKey& k) const {
    std::size_t h = 1469598103934665603ull;
    const auto* b = reinterpret_cast<const unsigned char*>(k.v);
    for (std::size_t i = 0; i < sizeof k.v; ++i) h = (h ^ b[i]) * 1099511628211ull;
    return h;
  }
};

struct Format {
  const char* assimp_id;  // for assimp's exporter; "" = our own writer (glTF, PLY)
  bool gltf;
  bool y_up;           // the format's own convention
  bool embed;          // textures inside the file
  bool vertex_colors;  // materials do not survive: carry colours per vertex
};

Format formatOf(const fs::path& path) {
  const std::string e = lowerExt(path);
  if (e == ".glb") return {"", true, true, true, false};
  if (e == ".gltf") return {"", true, true, false, false};
  if (e == ".obj") return {"obj", false, true, false, false};
  if (e == ".ply") return {"", false, false, false, true};
  throw Error(path.string(), "cannot write '" + e + "' files (use .glb, .gltf, .obj or .ply)");
}

}  // namespace

void saveScene(const Scene& scene, const fs::path& path, bool with_sidecar) {
  ExportOptions opt;
  opt.with_sidecar = with_sidecar;
  saveScene(scene, path, opt);
}

namespace {

// Triangle t's object in the export order: its id, or (unassigned) one past the last.
int objectKey(const Scene& scene, std::uint32_t t) {
  const int nobj = int(scene.objects.size()), o = scene.triangle_object[t];
  return o > 0 && o <= nobj ? o : nobj + 1;
}

// Export order: by object (unassigned last), then material; stable so ranges stay compact.
std::vector<std::uint32_t> exportOrder(const Scene& scene) {
  std::vector<std::uint32_t> order(scene.triangles.size());
  std::iota(order.begin(), order.end(), 0u);
  auto objKey = [&](std::uint32_t t) { return objectKey(scene, t); };
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const int oa = objKey(a), ob = objKey(b);
    return oa != ob ? oa < ob : scene.triangle_material[a] < scene.triangle_material[b];
  });
  return order;
}

// The materials as exported, each texture index into `pngs` (or -1); one default when none.
std::vector<ExportMaterial> exportMaterials(const Scene& scene, const std::vector<std::string>& pngs) {
  std::vector<ExportMaterial> mats;
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    mats.push_back({m.name.empty() ? "material_" + std::to_string(i) : m.name, m.diffuse,
                    m.texture >= 0 && std::size_t(m.texture) < pngs.size() ? m.texture : -1});
  }
  if (mats.empty()) mats.push_back({"default", Vec3(0.8f, 0.8f, 0.8f), -1});
  return mats;
}

struct ExportGeometry {
  std::vector<ExportMesh> meshes;
  std::vector<ExportNode> nodes;
};

// One mesh per (object, material) run of `order`, one node per object, vertices shared within
// a mesh; positions and normals turned to y up when asked.
ExportGeometry exportGeometry(const Scene& scene, const std::vector<std::uint32_t>& order, std::size_t materials,
                              bool y_up) {
  const std::size_t ntri = order.size();
  const int nobj = int(scene.objects.size());
  auto objKey = [&](std::uint32_t t) { return objectKey(scene, t); };
  const auto node_names = exportNodeNames(scene);
  const bool has_uv = scene.uvs.size() == scene.positions.size();
  const bool has_n = scene.normals.size() == scene.positions.size();
  const bool has_light = scene.light.size() == scene.positions.size();
  ExportGeometry out;
  auto put = [&](std::vector<float>& dst, const Vec3& p) {
    if (y_up)
      dst.insert(dst.end(), {p.x(), p.z(), -p.y()});
    else
      dst.insert(dst.end(), {p.x(), p.y(), p.z()});
  };
  for (std::size_t i = 0; i < ntri;) {
    const int ok = objKey(order[i]);
    std::size_t obj_end = i;
    while (obj_end < ntri && objKey(order[obj_end]) == ok) ++obj_end;
    ExportNode node;
    node.name = ok <= nobj ? node_names[std::size_t(ok - 1)] : kUnassignedNode;
    for (std::size_t j = i; j < obj_end;) {
      const int mat = scene.triangle_material[order[j]];
      std::size_t end = j;
      while (end < obj_end && scene.triangle_material[order[end]] == mat) ++end;
      ExportMesh mesh;
      mesh.material = mat >= 0 && std::size_t(mat) < materials ? mat : 0;
      std::unordered_map<VKey, std::uint32_t, VKeyHash> index;
      index.reserve((end - j) * 2);
      mesh.indices.reserve((end - j) * 3);
      for (std::size_t k = j; k < end; ++k) {
        const std::uint32_t t = order[k];
        const Vec3 fn = scene.faceNormal(t);
        for (int c = 0; c < 3; ++c) {
          const int v = scene.triangles[t][c];
          const Vec3& p = scene.positions[std::size_t(v)];
          const Vec3 n = has_n ? scene.normals[std::size_t(v)] : fn;
          const Vec2 u = has_uv ? scene.uvs[std::size_t(v)] : Vec2(0, 0);
          const Vec3 l = has_light ? scene.light[std::size_t(v)] : Vec3::Zero();
          const VKey key{{p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), u.x(), u.y(), l.x(), l.y(), l.z()}};
          auto [it, fresh] = index.emplace(key, std::uint32_t(mesh.positions.size() / 3));
          if (fresh) {
            put(mesh.positions, p);
            put(mesh.normals, n);
            mesh.uvs.insert(mesh.uvs.end(), {u.x(), u.y()});
            if (has_light) mesh.colors.insert(mesh.colors.end(), {l.x(), l.y(), l.z()});
          }
          mesh.indices.push_back(it->second);
        }
      }
      node.meshes.push_back(int(out.meshes.size()));
      out.meshes.push_back(std::move(mesh));
      j = end;
    }
    out.nodes.push_back(std::move(node));
    i = obj_end;
  }
  return out;
}

// The assimp scene of the geometry (OBJ goes through assimp's exporter); `files` names the
// texture files ([0] is the mesh).
std::unique_ptr<aiScene> assimpScene(const ExportGeometry& g, const std::vector<ExportMaterial>& mats,
                                     const std::vector<std::pair<std::string, std::string>>& files, bool has_uv,
                                     bool vertex_colors) {
  auto ai = std::make_unique<aiScene>();
  ai->mRootNode = new aiNode("emnav_scene");
  ai->mNumMaterials = unsigned(mats.size());
  ai->mMaterials = new aiMaterial*[ai->mNumMaterials];
  for (std::size_t i = 0; i < mats.size(); ++i) {
    auto* m = new aiMaterial();
    const aiString name(mats[i].name);
    m->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor4D c(mats[i].diffuse.x(), mats[i].diffuse.y(), mats[i].diffuse.z(), 1.0f);
    m->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
    if (mats[i].texture >= 0) {
      const aiString ref(files[std::size_t(mats[i].texture) + 1].first);
      m->AddProperty(&ref, AI_MATKEY_TEXTURE_DIFFUSE(0));
    }
    ai->mMaterials[i] = m;
  }
  ai->mNumMeshes = unsigned(g.meshes.size());
  ai->mMeshes = new aiMesh*[g.meshes.size()];
  std::vector<std::string> mesh_name(g.meshes.size());
  for (const auto& n : g.nodes)
    for (int k : n.meshes) mesh_name[std::size_t(k)] = n.name;
  for (std::size_t i = 0; i < g.meshes.size(); ++i) {
    const ExportMesh& em = g.meshes[i];
    auto* mesh = new aiMesh();
    ai->mMeshes[i] = mesh;
    const unsigned nv = unsigned(em.positions.size() / 3);
    mesh->mName = aiString(mesh_name[i]);
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = unsigned(em.material);
    mesh->mNumVertices = nv;
    mesh->mVertices = new aiVector3D[nv];
    mesh->mNormals = new aiVector3D[nv];
    std::memcpy(static_cast<void*>(mesh->mVertices), em.positions.data(), nv * sizeof(aiVector3D));
    std::memcpy(static_cast<void*>(mesh->mNormals), em.normals.data(), nv * sizeof(aiVector3D));
    if (has_uv) {
      mesh->mNumUVComponents[0] = 2;
      mesh->mTextureCoords[0] = new aiVector3D[nv];
      for (unsigned v = 0; v < nv; ++v) mesh->mTextureCoords[0][v] = aiVector3D(em.uvs[2 * v], em.uvs[2 * v + 1], 0);
    }
    if (vertex_colors) {
      const Vec3 d = mats[std::size_t(em.material)].diffuse;
      mesh->mColors[0] = new aiColor4D[nv];
      std::fill(mesh->mColors[0], mesh->mColors[0] + nv, aiColor4D(d.x(), d.y(), d.z(), 1.0f));
    }
    mesh->mNumFaces = unsigned(em.indices.size() / 3);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      mesh->mFaces[f].mNumIndices = 3;
      mesh->mFaces[f].mIndices = new unsigned[3]{em.indices[3 * f], em.indices[3 * f + 1], em.indices[3 * f + 2]};
    }
  }
  ai->mRootNode->mNumChildren = unsigned(g.nodes.size());
  ai->mRootNode->mChildren = new aiNode*[g.nodes.size()];
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    auto* node = new aiNode(g.nodes[n].name);
    node->mParent = ai->mRootNode;
    node->mNumMeshes = unsigned(g.nodes[n].meshes.size());
    node->mMeshes = new unsigned[node->mNumMeshes];
    std::copy(g.nodes[n].meshes.begin(), g.nodes[n].meshes.end(), node->mMeshes);
    ai->mRootNode->mChildren[n] = node;
  }
  return ai;
}

// The sidecar describes the triangles in the order the file holds them.
// `light`: the file carries the scene's baked light (glTF's COLOR_0), which the sidecar says.
void writeOrderedSidecar(const Scene& scene, const std::vector<std::uint32_t>& order, const fs::path& path, bool y_up,
                         bool light) {
  const int nobj = int(scene.objects.size());
  Scene ordered;
  ordered.source = path.filename().string();
  ordered.objects = scene.objects;
  ordered.categories = scene.categories;
  ordered.regions = scene.regions;
  ordered.positions = scene.positions;
  if (light) ordered.light = scene.light;  // only that there is some: "vertex_light"
  ordered.triangles.reserve(order.size());
  ordered.triangle_object.reserve(order.size());
  for (std::uint32_t t : order) {
    ordered.triangles.push_back(scene.triangles[t]);
    ordered.triangle_object.push_back(
        scene.triangle_object[t] > 0 && scene.triangle_object[t] <= nobj ? scene.triangle_object[t] : 0);
  }
  nlohmann::json j = semanticsToJson(ordered);
  j["up"] = y_up ? "y" : "z";
  writeJsonAtomic(sidecarPath(path), j);
}

}  // namespace

void saveScene(const Scene& scene, const fs::path& path, const ExportOptions& opt) {
  const Format fmt = formatOf(path);
  if (opt.up != "auto" && opt.up != "y" && opt.up != "z")
    throw Error(path.string(), "up must be auto, y or z, got '" + opt.up + "'");
  const bool y_up = opt.up == "auto" ? fmt.y_up : opt.up == "y";
  if (scene.triangles.empty()) throw Error(path.string(), "scene has no triangles to write");
  const std::vector<std::uint32_t> order = exportOrder(scene);
  const std::string stem = path.stem().string();

  // Textures as PNG (embedded in GLB, files next to the mesh otherwise; none in PLY).
  std::vector<std::string> pngs;
  if (!fmt.vertex_colors)
    for (const auto& t : scene.textures) pngs.push_back(encodePng(t));
  const std::vector<ExportMaterial> mats = exportMaterials(scene, pngs);
  const ExportGeometry geometry = exportGeometry(scene, order, mats.size(), y_up);

  std::vector<std::pair<std::string, std::string>> files;  // (name in the mesh's folder, bytes); [0] = mesh
  if (fmt.gltf) {
    files = writeGltf(path.filename().string(), stem, fmt.embed, geometry.nodes, geometry.meshes, mats, pngs);
  } else if (fmt.vertex_colors) {
    files.emplace_back(path.filename().string(), writePly(geometry.meshes, mats,
                                                          "written by emnav; objects and rooms in " +
                                                              path.filename().string() + ".semantics.json"));
  } else {
    files.emplace_back(path.filename().string(), std::string());
    for (std::size_t i = 0; i < pngs.size(); ++i)
      files.emplace_back(stem + "_texture_" + std::to_string(i) + ".png", pngs[i]);
  }
  const bool has_uv = scene.uvs.size() == scene.positions.size();
  const std::unique_ptr<aiScene> ai =
      fmt.assimp_id[0] ? assimpScene(geometry, mats, files, has_uv, fmt.vertex_colors) : std::make_unique<aiScene>();

  // Export into a private directory next to the target, then rename the files into place
  // (side files first, the mesh last), so that readers never see a half-written mesh.
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  AtomicPath staging(dir / ("." + path.filename().string() + ".export"));
  std::error_code ec;
  fs::create_directories(staging.tmp(), ec);
  if (ec) throw Error(path.string(), "cannot create a temporary directory: " + ec.message());
  const fs::path tmp_mesh = staging.tmp() / path.filename();
  if (!fmt.assimp_id[0]) {
    for (const auto& [name, bytes] : files) writeFileAtomic(staging.tmp() / name, bytes, dir / name);
  } else {
    Assimp::Exporter exporter;
    if (exporter.Export(ai.get(), fmt.assimp_id, tmp_mesh.string()) != aiReturn_SUCCESS)
      throw Error(path.string(), std::string("cannot write: ") + exporter.GetErrorString());
    for (std::size_t i = 1; i < files.size(); ++i)
      writeFileAtomic(staging.tmp() / files[i].first, files[i].second, dir / files[i].first);
  }
  for (const auto& entry : fs::directory_iterator(staging.tmp())) {
    if (entry.path().filename() == path.filename()) continue;
    fs::rename(entry.path(), dir / entry.path().filename(), ec);
    if (ec) throw Error((dir / entry.path().filename()).string(), "cannot write: " + ec.message());
  }
  if (opt.with_sidecar) writeOrderedSidecar(scene, order, path, y_up, fmt.gltf);
  fs::rename(tmp_mesh, path, ec);
  if (ec) throw Error(path.string(), "cannot write: " + ec.message());
}

}  // namespace emnav::assets
