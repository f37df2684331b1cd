#include "assets/importer.h"

#include "assets/mesh_precheck.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/ifc_text.h"
#include "assets/named_regions.h"
#include "assets/node_names.h"
#include "assets/semantics.h"
#include "assets/step_file.h"
#include "assets/texture_io.h"
#include "assets/validate.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <spdlog/spdlog.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace emnav::assets {
namespace fs = std::filesystem;

namespace {

using Mat3 = Eigen::Matrix3f;

std::string lowerExt(const fs::path& p) {
  std::string e = p.extension().string();
  for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::string oneLine(std::string s) {
  for (auto& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Axis conventions, per format, of what assimp hands back (assimp already turns IFC, 3DS
// and COLLADA (by its <up_axis>) into y-up; it leaves Blender, PLY, STL, 3MF and AMF in
// their native z-up). Everything else (glTF by its spec, OBJ, FBX without axis metadata,
// X, LWO, AC3D, ...) is treated as y-up.
bool formatIsZUp(const std::string& ext) {
  static const std::set<std::string> z_up = {".ply", ".stl", ".blend", ".3mf", ".amf"};
  return z_up.count(ext) > 0;
}

const Mat3& yUpToZUp() {
  static const Mat3 m = (Mat3() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // (x, y, z) -> (x, -z, y)
  return m;
}

bool metaNumber(const aiMetadata* md, const char* key, double& out) {
  if (!md) return false;
  for (unsigned i = 0; i < md->mNumProperties; ++i) {
    if (std::string(md->mKeys[i].C_Str()) != key) continue;
    const aiMetadataEntry& e = md->mValues[i];
    switch (e.mType) {
      case AI_INT32: out = *static_cast<const int32_t*>(e.mData); return true;
      case AI_UINT64: out = double(*static_cast<const uint64_t*>(e.mData)); return true;
      case AI_FLOAT: out = *static_cast<const float*>(e.mData); return true;
      case AI_DOUBLE: out = *static_cast<const double*>(e.mData); return true;
      default: return false;
    }
  }
  return false;
}

// FBX records its axis system: up, front and coord (right) axes with signs. emnav wants
// right -> +x, up -> +z, front (towards the viewer) -> -y.
bool fbxAxes(const aiScene* s, Mat3& out) {
  double up, up_s, front, front_s, coord, coord_s;
  const aiMetadata* md = s->mMetaData;
  if (!metaNumber(md, "UpAxis", up) || !metaNumber(md, "UpAxisSign", up_s) || !metaNumber(md, "FrontAxis", front) ||
      !metaNumber(md, "FrontAxisSign", front_s) || !metaNumber(md, "CoordAxis", coord) ||
      !metaNumber(md, "CoordAxisSign", coord_s))
    return false;
  const int u = int(up), f = int(front), c = int(coord);
  if (u < 0 || u > 2 || f < 0 || f > 2 || c < 0 || c > 2 || u == f || u == c || f == c) return false;
  out.setZero();
  out(0, c) = coord_s < 0 ? -1.f : 1.f;
  out(2, u) = up_s < 0 ? -1.f : 1.f;
  out(1, f) = front_s < 0 ? 1.f : -1.f;
  return true;
}

std::string percentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

class Loader {
 public:
  // vertex_light: the file's vertex colours are baked light (Scene::light, emnav's sidecar says so).
  Loader(const aiScene* ai, const fs::path& path, const Mat3& axis, float scale, std::vector<std::string>& warnings,
         bool vertex_light = false)
      : ai_(ai),
        path_(path),
        file_(path.string()),
        axis_(axis),
        scale_(scale),
        warnings_(warnings),
        vertex_light_(vertex_light) {
    out_.source = file_;
    out_.categories.push_back("unknown");
  }

  void run() { visit(ai_->mRootNode, aiMatrix4x4(), nullptr); }
  Scene& scene() { return out_; }
  // IFC spaces: volumes that say where a room is, not geometry to render (named_regions.h).
  std::vector<RegionShape>& spaces() { return spaces_; }
  std::vector<std::string>& nodeOfTriangle() { return node_of_triangle_; }

 private:
  static bool hasTriangles(const aiMesh* m) { return (m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) && m->mNumFaces; }

  // Nodes with a meaningful name own objects; generically named nodes (IfcMappedItem,
  // "Mesh.003", ...) give their triangles to the nearest meaningful ancestor.
  void visit(const aiNode* n, const aiMatrix4x4& parent, const aiNode* anchor) {
    const aiMatrix4x4 t = parent * n->mTransformation;
    const std::string name = n->mName.C_Str();
    if (name.rfind("IfcSpace_", 0) == 0) {
      addSpace(n, t, name);
      return;
    }
    const std::string cat = categoryFromNodeName(name);
    if (!cat.empty()) anchor = n;
    bool any = false;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) any |= hasTriangles(ai_->mMeshes[n->mMeshes[i]]);
    if (any) {
      int obj = 0;
      if (name != kUnassignedNode) {
        const aiNode* owner = anchor ? anchor : n;
        auto [it, fresh] = object_of_node_.emplace(owner, 0);
        if (fresh) {
          Object o;
          o.id = int(out_.objects.size()) + 1;
          o.name = owner->mName.length ? owner->mName.C_Str() : "object_" + std::to_string(o.id);
          o.category = categoryIndex(anchor ? categoryFromNodeName(anchor->mName.C_Str()) : "unknown");
          out_.objects.push_back(o);
          it->second = o.id;
        }
        obj = it->second;
      }
      for (unsigned i = 0; i < n->mNumMeshes; ++i) addMesh(ai_->mMeshes[n->mMeshes[i]], t, obj, name);
    }
    for (unsigned i = 0; i < n->mNumChildren; ++i) visit(n->mChildren[i], t, anchor);
  }

  int categoryIndex(const std::string& c) {
    const std::string name = c.empty() ? "unknown" : c;
    const int id = out_.categoryId(name);
    if (id >= 0) return id;
    out_.categories.push_back(name);
    return int(out_.categories.size()) - 1;
  }

  void addSpace(const aiNode* n, const aiMatrix4x4& t, const std::string& name) {
    RegionShape shape;
    shape.name = name;  // named from the IFC text once the file is read (regionShapes)
    shape.volume = true;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* m = ai_->mMeshes[n->mMeshes[i]];
      if (!hasTriangles(m)) continue;
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;
        std::array<Vec3, 3> tri;
        for (int k = 0; k < 3; ++k) tri[std::size_t(k)] = worldPoint(t, m->mVertices[face.mIndices[k]]);
        shape.triangles.push_back(tri);
      }
    }
    spaces_.push_back(std::move(shape));
  }

  Vec3 worldPoint(const aiMatrix4x4& t, const aiVector3D& p) const {
    const aiVector3D q = t * p;
    return axis_ * Vec3(q.x, q.y, q.z) * scale_;
  }

  void addMesh(const aiMesh* m, const aiMatrix4x4& t, int obj, const std::string& node) {
    if (!hasTriangles(m)) return;
    Mat3 lin;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) lin(r, c) = t[r][c];
    const Vec3 trans(t.a4, t.b4, t.c4);
    const Mat3 to_world = axis_ * lin * scale_;
    const Mat3 normal_m = axis_ * lin.inverse().transpose();
    const bool flip = lin.determinant() * axis_.determinant() < 0.0f;
    const int base = int(out_.positions.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      out_.positions.push_back(to_world * Vec3(p.x, p.y, p.z) + axis_ * trans * scale_);
      Vec3 nn(0, 0, 1);
      if (m->mNormals) {
        nn = normal_m * Vec3(m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z);
        const float len = nn.norm();
        nn = len > 0 && std::isfinite(len) ? Vec3(nn / len) : Vec3(0, 0, 1);
      }
      out_.normals.push_back(nn);
      out_.uvs.push_back(m->mTextureCoords[0] ? Vec2(m->mTextureCoords[0][v].x, m->mTextureCoords[0][v].y)
                                              : Vec2(0, 0));
      if (vertex_light_) {
        const aiColor4D c = m->HasVertexColors(0) ? m->mColors[0][v] : aiColor4D(1, 1, 1, 1);
        out_.light.push_back(Vec3(c.r, c.g, c.b));
      }
    }
    const int mat = material(m->mMaterialIndex, m);
    const bool colours = !vertex_light_ && m->HasVertexColors(0) && out_.materials[std::size_t(mat)].texture < 0;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      Eigen::Vector3i tri(base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2]));
      if (flip) std::swap(tri[1], tri[2]);
      out_.triangles.push_back(tri);
      int tm = mat;
      if (colours) {
        aiColor4D c(0, 0, 0, 0);
        for (int k = 0; k < 3; ++k) c = c + m->mColors[0][face.mIndices[k]];
        tm = colourMaterial(m->mMaterialIndex, Vec3(c.r, c.g, c.b) / 3.0f);
      }
      out_.triangle_material.push_back(tm);
      out_.triangle_object.push_back(obj);
      node_of_triangle_.push_back(node);
    }
  }

  // Vertex-coloured meshes (scans, PLY): one material per colour, quantised to 5 bits per
  // channel so that the material count stays bounded (<= 32768 per source material).
  int colourMaterial(unsigned ai_mat, const Vec3& c) {
    auto q = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 31.0f)); };
    const int key = (q(c.x()) << 10) | (q(c.y()) << 5) | q(c.z());
    auto [it, fresh] = colour_materials_.emplace(std::make_pair(ai_mat, key), 0);
    if (fresh) {
      Material mm;
      mm.name = "vertex_colour_" + std::to_string(key);
      mm.diffuse = Vec3(float(key >> 10), float((key >> 5) & 31), float(key & 31)) / 31.0f;
      out_.materials.push_back(mm);
      it->second = int(out_.materials.size()) - 1;
    }
    return it->second;
  }

  int material(unsigned idx, const aiMesh* mesh) {
    auto it = materials_.find(idx);
    if (it != materials_.end()) return it->second;
    Material mm;
    if (idx < ai_->mNumMaterials) {
      const aiMaterial* am = ai_->mMaterials[idx];
      aiString name;
      if (am->Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS) mm.name = name.C_Str();
      aiColor4D c;
      if (am->Get(AI_MATKEY_BASE_COLOR, c) == aiReturn_SUCCESS ||
          am->Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS)
        mm.diffuse = Vec3(c.r, c.g, c.b).cwiseMax(0.0f).cwiseMin(1.0f);
      aiString tex;
      if (am->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == aiReturn_SUCCESS ||
          am->GetTexture(aiTextureType_BASE_COLOR, 0, &tex) == aiReturn_SUCCESS)
        mm.texture = texture(tex.C_Str(), mm.name, mesh);
    }
    if (mm.name.empty()) mm.name = "material_" + std::to_string(idx);
    out_.materials.push_back(mm);
    const int id = int(out_.materials.size()) - 1;
    materials_.emplace(idx, id);
    return id;
  }

  int texture(const std::string& ref, const std::string& material, const aiMesh* mesh) {
    if (ref.empty()) return -1;
    auto cached = textures_.find(ref);
    if (cached != textures_.end()) return cached->second;
    Texture t;
    std::string why;
    bool ok = false;
    const auto [emb, emb_index] = ai_->GetEmbeddedTextureAndIndex(ref.c_str());
    if (emb) {
      const std::string source = "embedded:" + std::to_string(emb_index);
      if (emb->mHeight == 0) {
        ok = decodeTexture(emb->pcData, emb->mWidth, source, t, &why);
      } else {  // raw BGRA texels
        t.source = source;
        t.width = int(emb->mWidth);
        t.height = int(emb->mHeight);
        t.channels = 4;
        t.texels.resize(std::size_t(t.width) * t.height * 4);
        for (std::size_t i = 0; i < std::size_t(t.width) * t.height; ++i) {
          const aiTexel& x = emb->pcData[i];
          t.texels[4 * i] = x.r, t.texels[4 * i + 1] = x.g, t.texels[4 * i + 2] = x.b, t.texels[4 * i + 3] = x.a;
        }
        ok = t.width > 0 && t.height > 0;
        if (!ok) why = "empty embedded texture";
      }
    } else if (!ref.empty() && ref[0] == '*') {
      why = "no embedded texture " + ref + " in the file";
    } else {
      // Relative to the mesh; exporters also write Windows separators, URL escapes and
      // absolute paths from the author's machine, so try the bare file name last.
      std::string r = percentDecode(ref);
      for (auto& c : r)
        if (c == '\\') c = '/';
      const fs::path dir = path_.parent_path();
      std::vector<fs::path> candidates = {dir / r, fs::path(r), dir / fs::path(r).filename()};
      why = "no such file (looked for " + (dir / r).string() + ")";
      for (const auto& c : candidates) {
        std::error_code ec;
        if (!fs::is_regular_file(c, ec)) continue;
        ok = loadTextureFile(c, t, &why);
        break;
      }
      t.source = r;
    }
    int id = -1;
    if (ok) {
      out_.textures.push_back(std::move(t));
      id = int(out_.textures.size()) - 1;
    } else {
      const std::string mesh_name = mesh && mesh->mName.length ? mesh->mName.C_Str() : "?";
      warnings_.push_back(file_ + ": texture '" + ref + "' of material '" + material + "' (mesh '" + mesh_name +
                          "') cannot be read: " + why + "; using the material colour");
    }
    textures_.emplace(ref, id);
    return id;
  }

  const aiScene* ai_;
  fs::path path_;
  std::string file_;
  Mat3 axis_;
  float scale_;
  std::vector<std::string>& warnings_;
  bool vertex_light_ = false;
  Scene out_;
  std::vector<std::string> node_of_triangle_;
  std::vector<RegionShape> spaces_;
  std::map<const aiNode*, int> object_of_node_;
  std::unordered_map<unsigned, int> materials_;
  std::map<std::pair<unsigned, int>, int> colour_materials_;
  std::unordered_map<std::string, int> textures_;
};

// The rooms a mesh names itself (named_regions.h): IFC spaces, named by their LongName in
// the IFC text, and room_<Name> / floor_<Name> objects.
std::vector<RegionShape> regionShapes(const fs::path& path, const std::string& ext, const Scene& scene,
                                      std::vector<RegionShape> spaces) {
  if (!spaces.empty()) {
    const auto info = ext == ".ifc" ? readIfcSpaces(path) : std::map<std::string, IfcSpace>{};
    for (RegionShape& s : spaces) {
      // assimp's node name: IfcSpace_<Name>_<GlobalId>; a GlobalId has 22 characters.
      const std::string node = s.name;
      const auto it = node.size() > 22 ? info.find(node.substr(node.size() - 22)) : info.end();
      if (it != info.end()) {
        s.name = !it->second.long_name.empty() ? it->second.long_name : it->second.name;
        s.external = it->second.external;
        s.zone = it->second.zone;
      } else {
        s.name = node.size() > 32 ? node.substr(9, node.size() - 32) : node.substr(9);
      }
    }
  }
  std::map<int, std::size_t> shape_of_object;
  for (const Object& o : scene.objects) {
    const std::string room = roomNameOfNode(o.name);
    if (room.empty()) continue;
    shape_of_object[o.id] = spaces.size();
    RegionShape s;
    s.name = room;
    spaces.push_back(std::move(s));
  }
  if (!shape_of_object.empty())
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      const auto it = shape_of_object.find(scene.triangle_object[t]);
      if (it == shape_of_object.end()) continue;
      const auto& v = scene.triangles[t];
      spaces[it->second].triangles.push_back(
          {scene.positions[std::size_t(v[0])], scene.positions[std::size_t(v[1])], scene.positions[std::size_t(v[2])]});
    }
  return spaces;
}

// The one assimp read of a mesh, shared by loadScene and its trial (trialReadMesh).
const aiScene* readWithAssimp(Assimp::Importer& importer, const fs::path& path) {
  // ValidateDataStructure runs first: without it a face index beyond the vertices (a corrupt
  // binary PLY, found by fuzzing) reaches the later steps, which crash on it.
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
  // IFC spaces' volumes give the rooms (kept out of the rendered triangles by the Loader).
  if (lowerExt(path) == ".ifc") importer.SetPropertyBool(AI_CONFIG_IMPORT_IFC_SKIP_SPACE_REPRESENTATIONS, false);
  return importer.ReadFile(path.string(), flags);
}

}  // namespace

void trialReadMesh(const fs::path& path) {
  Assimp::Importer importer;
  readWithAssimp(importer, path);
}

Scene loadScene(const fs::path& path, const ImportOptions& opt, std::vector<std::string>* warnings_out) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(file, "no such file");
  if (fs::is_directory(path, ec)) throw Error(file, "is a directory, expected a mesh file");
  if (opt.up != "auto" && opt.up != "y" && opt.up != "z")
    throw Error(file, "up must be auto, y or z, got '" + opt.up + "'");
  if (!(opt.scale > 0.0f) || !std::isfinite(opt.scale))
    throw Error(file, "scale must be a positive number, got " + std::to_string(opt.scale));
  std::vector<std::string> warnings;

  nlohmann::json sidecar;
  const fs::path sc_path = sidecarPath(path);
  const bool has_sidecar = opt.load_sidecar && fs::exists(sc_path, ec);
  if (has_sidecar) sidecar = readJson(sc_path);

  // assimp 5.2 reads IFC2x and IFC2x3 only; an IFC4 file fails deep inside with a message about
  // one entity's field, which says nothing of what to do.
  const std::string ext = lowerExt(path);
  if (ext == ".ifc") {
    const std::string schema = readStepSchema(path);
    if (schema.rfind("IFC4", 0) == 0)
      throw Error(file, "an " + schema +
                            " file, which assimp 5.2 cannot read (it reads IFC2x and IFC2x3): export "
                            "the model as IFC2x3 from the BIM tool that made it");
  }
  // Malformed files assimp would hang or crash on: rejected, or read once in a child first.
  precheckMesh(
      path, [&] { trialReadMesh(path); }, opt.assimp_timeout_s);
  Assimp::Importer imp;
  const aiScene* ai = readWithAssimp(imp, path);
  if (!ai) throw Error(file, "cannot read: " + oneLine(imp.GetErrorString()));
  if (!ai->mRootNode) throw Error(file, "cannot read: the file has no scene graph");

  // Axis change into emnav's frame (z up) and units (metres).
  std::string up = opt.up;
  if (up == "auto" && has_sidecar && sidecar.is_object() && sidecar.contains("up")) {
    const auto& u = sidecar["up"];
    if (!u.is_string() || (u != "y" && u != "z"))
      throw Error(sc_path.string(), "up: expected \"y\" or \"z\", got " + u.dump());
    up = u.get<std::string>();
  }
  Mat3 axis = yUpToZUp();
  float unit = 1.0f;
  if (up == "z" || (up == "auto" && formatIsZUp(ext))) axis.setIdentity();
  if (ext == ".fbx") {
    Mat3 fbx;
    if (up == "auto" && fbxAxes(ai, fbx)) axis = fbx;
    // FBX positions are in the file's unit; UnitScaleFactor is that unit in centimetres.
    double usf = 0.0;
    if (metaNumber(ai->mMetaData, "UnitScaleFactor", usf) && usf > 0.0 && std::isfinite(usf)) unit = float(usf / 100.0);
  }

  bool vertex_light = false;
  if (has_sidecar && sidecar.is_object() && sidecar.contains("vertex_light")) {
    if (!sidecar["vertex_light"].is_boolean())
      throw Error(sc_path.string(), "vertex_light: expected true or false, got " + sidecar["vertex_light"].dump());
    vertex_light = sidecar["vertex_light"].get<bool>();
  }
  Loader loader(ai, path, axis, unit * opt.scale, warnings, vertex_light);
  loader.run();
  Scene scene = std::move(loader.scene());
  if (scene.materials.empty()) scene.materials.push_back(Material{"default", Vec3(0.8f, 0.8f, 0.8f), -1});
  validateScene(scene, file, warnings);
  if (has_sidecar) {
    applySemantics(sidecar, sc_path.string(), loader.nodeOfTriangle(), scene);
  } else {
    computeObjectBounds(scene);
    addNamedRegions(scene, regionShapes(path, ext, scene, std::move(loader.spaces())), &warnings);
    assignRegions(scene);
  }
  if (opt.log_warnings)
    for (const auto& w : warnings) spdlog::warn("{}", w);
  if (warnings_out) warnings_out->insert(warnings_out->end(), warnings.begin(), warnings.end());
  return scene;
}

}  // namespace emnav::assets
