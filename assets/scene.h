// The Scene data model: one triangle soup with per-triangle material and semantics, plus rooms.
//
// World frame: z up, metres (MatterSim). A Scene is immutable once built (share it as
// std::shared_ptr<const Scene>); per-episode state lives elsewhere.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace emnav::assets {

using Vec2 = Eigen::Vector2f;
using Vec3 = Eigen::Vector3f;

struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<float>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<float>::infinity());
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  bool empty() const { return !(min.array() <= max.array()).all(); }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
  Vec3 center() const { return (min + max) * 0.5f; }
};

// 8-bit sRGB texels, row-major, top row first (as stb_image loads them).
struct Texture {
  std::string source;  // file name or "embedded:N", for messages
  int width = 0;
  int height = 0;
  int channels = 3;  // 3 (RGB) or 4 (RGBA)
  std::vector<std::uint8_t> texels;
};

struct Material {
  std::string name;
  Vec3 diffuse = Vec3(0.8f, 0.8f, 0.8f);  // linear 0..1 multiplier of the texture, or the colour
  int texture = -1;                       // index into Scene::textures, -1 for none
};

// An object instance: everything with one id (a bed, a wall, a floor tile of room 3).
// Id 0 is reserved for "nothing" in id images, so object ids start at 1 (= index + 1).
struct Object {
  int id = 0;
  std::string name;  // node name in the mesh file, or the sidecar's name
  int category = 0;  // index into Scene::categories; 0 = "unknown"
  int region = -1;   // index into Scene::regions, -1 if outside every room
  Aabb bounds;
};

// A room. Its floor polygon is in the xy plane at height floor_z (counter-clockwise).
struct Region {
  int id = 0;         // index into Scene::regions
  std::string label;  // room type: "kitchen", "bedroom", ... (R2R/Matterport region labels)
  std::string name;   // unique name, e.g. "bedroom_2"
  std::string zone;   // the file's grouping of rooms into a dwelling (an IfcZone); "" none
  int level = 0;      // floor level, 0 = ground floor
  float floor_z = 0.0f;
  float height = 2.7f;  // floor to ceiling
  std::vector<Vec2> polygon;
  bool contains(const Vec2& p) const;  // point in polygon (even-odd)
  bool contains(const Vec3& p) const;  // ... and between floor_z - 0.5 and the ceiling
  float area() const;
};

struct Scene {
  std::string source;  // file it came from, for messages

  // Vertices (indexed by Triangle::v).
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // per vertex, unit length
  std::vector<Vec2> uvs;      // per vertex; (0,0) when the mesh has none
  // Per vertex: baked light, the linear 0..1 multiplier of the albedo that replaces the
  // renderers' headlight (render/light_bake.h); empty for a scene without baked light.
  std::vector<Vec3> light;

  // Triangles and their per-triangle attributes (all the same length).
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> triangle_material;  // index into materials
  std::vector<int> triangle_object;    // object id (1-based), 0 for none
  std::vector<int> triangle_region;    // region index, -1 for none

  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Object> objects;          // objects[i].id == i + 1
  std::vector<std::string> categories;  // categories[0] == "unknown"
  std::vector<Region> regions;

  std::size_t triangleCount() const { return triangles.size(); }
  Aabb bounds() const;
  Vec3 faceNormal(std::size_t tri) const;  // unit geometric normal, (v1-v0)x(v2-v0)
  int categoryOfTriangle(std::size_t tri) const;
  int categoryId(const std::string& name) const;  // -1 if unknown name
  // The room that contains point p (z-aware), or -1.
  int regionAt(const Vec3& p) const;
};

using ScenePtr = std::shared_ptr<const Scene>;

// Fills triangle_region from the region polygons (triangle centroid test; floors and
// walls of a room belong to it) and objects' region from their bounds' centre. Call after
// regions and objects are known.
void assignRegions(Scene& scene);

// Recomputes Object::bounds from the triangles.
void computeObjectBounds(Scene& scene);

}  // namespace emnav::assets
