// A vertical quad of a wall face, the one primitive that house walls, and the windows set in
// them, are drawn with.
#pragma once

#include "assets/scene_builder.h"

#include <Eigen/Core>

#include <utility>

namespace emnav::scenes {

// From plan point p to q between heights z0 and z1, facing along the plan direction n.
inline void wallQuad(assets::SceneBuilder& b, Eigen::Vector2f p, Eigen::Vector2f q, float z0, float z1,
                     const Eigen::Vector2f& n, int m, int obj) {
  using assets::Vec3;
  if ((q - p).norm() < 1e-5f || z1 - z0 < 1e-5f) return;
  // (q - p) x up points to the right of p->q; we want it along n.
  const Eigen::Vector2f d = q - p;
  const float cross_x = d.y(), cross_y = -d.x();  // (d, 0) x (0, 0, 1)
  if (cross_x * n.x() + cross_y * n.y() < 0) std::swap(p, q);
  b.quad(Vec3(p.x(), p.y(), z0), Vec3(q.x(), q.y(), z0), Vec3(q.x(), q.y(), z1), Vec3(p.x(), p.y(), z1), m, obj);
}

}  // namespace emnav::scenes
