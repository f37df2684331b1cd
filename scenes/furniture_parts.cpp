#include "scenes/furniture_parts.h"

#include <cmath>

namespace emnav::scenes {

using assets::Vec3;

Vec3 Parts::world(float x, float y, float z) const {
  float wx = x, wy = y;
  switch (it_.quarter & 3) {
    case 1: wx = -y, wy = x; break;
    case 2: wx = -x, wy = -y; break;
    case 3: wx = y, wy = -x; break;
    default: break;
  }
  return {c_.x() + wx, c_.y() + wy, it_.z0 + z};
}

void Parts::box(float x0, float y0, float z0, float x1, float y1, float z1, const Paint& p) {
  if (x1 <= x0 || y1 <= y0 || z1 <= z0) return;
  const Vec3 a = world(x0, y0, z0), c = world(x1, y1, z1);
  b_.box(a.cwiseMin(c), a.cwiseMax(c), mc_.get(p), obj_);
  // Visible surface: top, front and sides (the back faces a wall, the bottom the floor).
  const float dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
  area_[p.name] += dx * dy + dx * dz + 2.0f * dy * dz;
}

void Parts::cyl(float x, float y, float z, float r, float h, const Paint& p, int seg, float r_top) {
  if (r_top < 0) r_top = r;
  b_.cylinder(world(x, y, z), r, h, mc_.get(p), obj_, seg, r_top);
  area_[p.name] += float(M_PI) * (r + r_top) * h + float(M_PI) * r_top * r_top;
}

void Parts::cylFront(float x, float z, float y0, float y1, float r, const Paint& p, int seg) {
  const int m = mc_.get(p);
  const Vec3 p0 = world(x, y0, z), p1 = world(x, y1, z);
  const Vec3 axis = (p1 - p0).normalized();
  const Vec3 u = Vec3(0, 0, 1), v = axis.cross(u);
  for (int i = 0; i < seg; ++i) {
    const float a0 = 2.0f * float(M_PI) * i / seg, a1 = 2.0f * float(M_PI) * (i + 1) / seg;
    const Vec3 d0 = (u * std::cos(a0) + v * std::sin(a0)) * r, d1 = (u * std::cos(a1) + v * std::sin(a1)) * r;
    tri(p0 + d0, p0 + d1, p1 + d1, d0 + d1, m);
    tri(p0 + d0, p1 + d1, p1 + d0, d0 + d1, m);
    tri(p1, p1 + d0, p1 + d1, axis, m);
    tri(p0, p0 + d1, p0 + d0, -axis, m);
  }
  area_[p.name] += 2.0f * float(M_PI) * r * (y1 - y0) * 0.5f + float(M_PI) * r * r;
}

std::string Parts::dominant() const {
  std::string best;
  float ba = -1;
  for (const auto& [name, a] : area_)
    if (a > ba) ba = a, best = name;
  return best;
}

void Parts::tri(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& out, int m) {
  if ((b - a).cross(c - a).dot(out) >= 0)
    b_.triangle(a, b, c, m, obj_);
  else
    b_.triangle(a, c, b, m, obj_);
}

}  // namespace emnav::scenes
