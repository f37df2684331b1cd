// A vertical quad of a wall face, the one primitive that house walls, and the windows set in
// them, are drawn with.
#pragma once

#include "assets/scene_builder.h"

#include <Eigen/Core>

#include <utility>

namespace emnav::scenes {

// From plan point p to q between heights z0 and z1, facing along the plan direction n.
// uv_metres > 0 (a textured wall: wallpaper, tiles): texture coordinates in world metres /
// uv_metres, u along the (axis-aligned) wall and v up from height v_origin, so that the pattern
// runs on across the quads a wall is cut into at doors and windows; 0: the quad's own uv.
inline void wallQuad(assets::SceneBuilder& b, Eigen::Vector2f p, Eigen::Vector2f q, float z0, float z1,
                     const Eigen::Vector2f& n, int m, int obj, float uv_metres = 0, float v_origin = 0) {
  using assets::Vec2;
  using assets::Vec3;
  if ((q - p).norm() < 1e-5f || z1 - z0 < 1e-5f) return;
  // (q - p) x up points to the right of p->q; we want it along n.
  const Eigen::Vector2f d = q - p;
  const float cross_x = d.y(), cross_y = -d.x();  // (d, 0) x (0, 0, 1)
  if (cross_x * n.x() + cross_y * n.y() < 0) std::swap(p, q);
  const Vec3 a(p.x(), p.y(), z0), c(q.x(), q.y(), z0), e(q.x(), q.y(), z1), f(p.x(), p.y(), z1);
  if (uv_metres <= 0) return b.quad(a, c, e, f, m, obj);
  // One of x, y is constant along the wall, so x + y is the distance along it plus a constant.
  auto uv = [&](const Vec3& v) { return Vec2((v.x() + v.y()) / uv_metres, (v.z() - v_origin) / uv_metres); };
  b.triangle(a, c, e, m, obj, uv(a), uv(c), uv(e));
  b.triangle(a, e, f, m, obj, uv(a), uv(e), uv(f));
}

}  // namespace emnav::scenes
