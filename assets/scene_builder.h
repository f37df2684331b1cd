// Builds a Scene from primitives in code: test scenes, the shipped example, generated houses.
// Faces are flat-shaded (each face gets its own vertices) and front faces are
// counter-clockwise seen from outside, as in the mesh formats.
#pragma once

#include "assets/scene.h"

namespace emnav::assets {

class SceneBuilder {
 public:
  SceneBuilder();

  int addTexture(Texture t);
  // Returns the material's index; materials are not deduplicated.
  int addMaterial(const std::string& name, const Vec3& diffuse, int texture = -1);
  int category(const std::string& name);  // id of the category, added if new
  // Returns the new object's id (1-based).
  int addObject(const std::string& name, const std::string& category);
  int addRegion(Region r);  // sets r.id; returns it

  // uv per corner; the normal is the face's.
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c, int material, int object, const Vec2& ua = Vec2(0, 0),
                const Vec2& ub = Vec2(1, 0), const Vec2& uc = Vec2(1, 1));
  // A planar quad a-b-c-d (counter-clockwise seen from the front); uv in metres / uv_scale.
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int material, int object,
            float uv_scale = 1.0f);
  // An axis-aligned box; inward = faces point inside (a room seen from within).
  void box(const Vec3& min, const Vec3& max, int material, int object, bool inward = false);
  // A vertical cylinder (or cone when r_top != r) with caps.
  void cylinder(const Vec3& base_center, float r, float height, int material, int object, int segments = 16,
                float r_top = -1.0f);
  // Appends another scene's geometry, materials, textures, categories and objects (regions too).
  void append(const Scene& other);
  // Appends another scene's triangles moved by `T` (a mirroring T keeps faces front-facing)
  // as one object of this builder's, e.g. a furniture model placed in a house. Its
  // materials come along, or all triangles take `material` when it is >= 0.
  void appendInstance(const Scene& other, const Eigen::Affine3f& T, int object, int material = -1);

  std::size_t triangleCount() const { return scene_.triangles.size(); }
  const Scene& peek() const { return scene_; }  // what is built so far (no bounds, no regions)
  // Finishes: object bounds, triangle regions. The builder is left empty.
  Scene build();

 private:
  Scene scene_;
};

}  // namespace emnav::assets
