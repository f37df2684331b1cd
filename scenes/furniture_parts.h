// The parts of one furniture item: boxes and cylinders given in the item's local frame (x
// across the front, y from the back at the wall to the front, z up; see Item), turned by its
// quarter turns into the world and emitted as one object. Keeps the visible area per paint, for
// the item's dominant colour. The kind table's builders (furniture_geometry.h) draw with it.
#pragma once

#include "assets/scene_builder.h"
#include "scenes/furniture.h"
#include "scenes/house_style.h"

#include <map>
#include <string>

namespace emnav::scenes {

class Parts {
 public:
  Parts(const Item& it, assets::SceneBuilder& b, int object, MaterialCache& mc)
      : it_(it), b_(b), obj_(object), mc_(mc), c_(it.footprint.center()) {}

  assets::Vec3 world(float x, float y, float z) const;
  void box(float x0, float y0, float z0, float x1, float y1, float z1, const Paint& p);
  // Vertical cylinder (cone when r_top differs) standing at local (x, y, z).
  void cyl(float x, float y, float z, float r, float h, const Paint& p, int seg = 16, float r_top = -1.0f);
  // Cylinder lying along local y (its axis points out of the front), from y0 to y1.
  void cylFront(float x, float z, float y0, float y1, float r, const Paint& p, int seg = 20);
  // The paint with the largest visible area.
  std::string dominant() const;

 private:
  // A triangle wound so that its normal points along `out`.
  void tri(const assets::Vec3& a, const assets::Vec3& b, const assets::Vec3& c, const assets::Vec3& out, int m);
  const Item& it_;
  assets::SceneBuilder& b_;
  int obj_;
  MaterialCache& mc_;
  Vec2 c_;
  std::map<std::string, float> area_;
};

}  // namespace emnav::scenes
