#include "sim/nav/stair_detection.h"

#include "assets/stair_rules.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>

namespace emnav::sim {
namespace {

using assets::Vec3;

// A level patch of upward triangles sharing vertices at one height.
struct Patch {
  std::vector<std::size_t> triangles;
  float z = 0, area = 0;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  float cx = 0, cy = 0;  // area-weighted centroid
};

int findRoot(std::vector<int>& parent, int a) {
  while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
  return a;
}

std::vector<Patch> levelPatches(const assets::Scene& scene) {
  std::vector<std::size_t> up;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const Vec3 n = scene.faceNormal(t);
    if (n.z() > 0.97f) up.push_back(t);
  }
  // Triangles touching at a vertex (welded at 1 mm) belong to one patch.
  std::map<std::tuple<int, int, int>, int> first_at;
  std::vector<int> parent(up.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < up.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = scene.positions[std::size_t(scene.triangles[up[k]][c])];
      const auto key = std::make_tuple(int(std::lround(p.x() * 1000)), int(std::lround(p.y() * 1000)),
                                       int(std::lround(p.z() * 1000)));
      auto [it, fresh] = first_at.emplace(key, int(k));
      if (!fresh) parent[std::size_t(findRoot(parent, int(k)))] = findRoot(parent, it->second);
    }
  std::map<int, Patch> by_root;
  for (std::size_t k = 0; k < up.size(); ++k) {
    Patch& pt = by_root[findRoot(parent, int(k))];
    const auto& tri = scene.triangles[up[k]];
    const Vec3 &a = scene.positions[std::size_t(tri[0])], &b = scene.positions[std::size_t(tri[1])],
               &c = scene.positions[std::size_t(tri[2])];
    const float area = 0.5f * (b - a).cross(c - a).norm();
    pt.triangles.push_back(up[k]);
    pt.z += area * (a.z() + b.z() + c.z()) / 3, pt.area += area;
    pt.cx += area * (a.x() + b.x() + c.x()) / 3, pt.cy += area * (a.y() + b.y() + c.y()) / 3;
    for (const Vec3* p : {&a, &b, &c})
      pt.x0 = std::min(pt.x0, p->x()), pt.x1 = std::max(pt.x1, p->x()), pt.y0 = std::min(pt.y0, p->y()),
      pt.y1 = std::max(pt.y1, p->y());
  }
  std::vector<Patch> out;
  for (auto& [root, pt] : by_root)
    if (pt.area > 1e-4f) {
      pt.z /= pt.area, pt.cx /= pt.area, pt.cy /= pt.area;
      out.push_back(std::move(pt));
    }
  return out;
}

// Horizontal gap between two patches' boxes (0 where they touch or overlap).
float gap(const Patch& a, const Patch& b) {
  const float dx = std::max({0.0f, a.x0 - b.x1, b.x0 - a.x1}), dy = std::max({0.0f, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

// Does one of the patch's triangles cover (x, y) in the plan?
bool covers(const assets::Scene& scene, const Patch& pt, float x, float y) {
  for (std::size_t t : pt.triangles) {
    const auto& tri = scene.triangles[t];
    const Vec3 &a = scene.positions[std::size_t(tri[0])], &b = scene.positions[std::size_t(tri[1])],
               &c = scene.positions[std::size_t(tri[2])];
    const float d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
    if (std::abs(d) < 1e-12f) continue;
    const float u = ((b.y() - c.y()) * (x - c.x()) + (c.x() - b.x()) * (y - c.y())) / d;
    const float v = ((c.y() - a.y()) * (x - c.x()) + (a.x() - c.x()) * (y - c.y())) / d;
    if (u >= 0 && v >= 0 && u + v <= 1) return true;
  }
  return false;
}

// Does one of the floor's triangles come within `reach` of the tread's box in the plan?
bool touches(const assets::Scene& scene, const Patch& floor, const Patch& tread, float reach) {
  for (std::size_t t : floor.triangles) {
    Patch one;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = scene.positions[std::size_t(scene.triangles[t][k])];
      one.x0 = std::min(one.x0, p.x()), one.x1 = std::max(one.x1, p.x());
      one.y0 = std::min(one.y0, p.y()), one.y1 = std::max(one.y1, p.y());
    }
    if (gap(one, tread) <= reach) return true;
  }
  return false;
}

}  // namespace

std::vector<bool> detectStairTreads(const assets::Scene& scene) {
  std::vector<bool> out(scene.triangles.size(), false);
  const std::vector<Patch> patches = levelPatches(scene);
  const int n = int(patches.size());
  auto isFloor = [&](int i) { return patches[std::size_t(i)].area >= 4.0f; };
  auto isTread = [&](int i) { return !isFloor(i) && patches[std::size_t(i)].area >= 0.05f; };
  // a -> b: b is one step above a (a floor's edge to a first tread, a tread to the next, a last
  // tread to the floor above). Between treads the going is checked on the centroids, with room
  // for winders and a landing's larger extent. Where a run meets a floor the step may be lower
  // (the top tread is often modelled flush with the floor's finish: 5 cm in the FZK-Haus).
  std::vector<std::vector<int>> up(static_cast<std::size_t>(n)), down(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const Patch &pa = patches[std::size_t(a)], &pb = patches[std::size_t(b)];
      const float rise = pb.z - pa.z;
      if (!isTread(a) && !isTread(b)) continue;
      const float min_rise = isFloor(a) || isFloor(b) ? 0.02f : assets::kStairRiseMin;
      if (rise < min_rise || rise > assets::kStairRiseMax || gap(pa, pb) > 0.05f) continue;
      if ((isFloor(a) && !isTread(b)) || (isFloor(b) && !isTread(a))) continue;
      // The floor above a run's last tread ends where the tread begins (the stair's opening);
      // a board under a floor that runs on over it is a shelf under a ceiling.
      if (isFloor(b) && (covers(scene, pb, pa.cx, pa.cy) || !touches(scene, pb, pa, 0.05f))) continue;
      if (isTread(a) && isTread(b)) {
        const float d = std::hypot(pb.cx - pa.cx, pb.cy - pa.cy);
        const float extent = 0.5f * std::max({pa.x1 - pa.x0, pa.y1 - pa.y0, pb.x1 - pb.x0, pb.y1 - pb.y0});
        if (d < 0.5f * assets::kStairGoingMin || d > assets::kStairGoingMax + extent) continue;
      }
      up[std::size_t(a)].push_back(b), down[std::size_t(b)].push_back(a);
    }
  // Treads on an upward run from a floor to a floor at least kStairMinClimb above it.
  auto reach = [&](int from, const std::vector<std::vector<int>>& next) {
    std::vector<bool> seen(std::size_t(n), false);
    std::queue<int> q;
    q.push(from);
    seen[std::size_t(from)] = true;
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      for (int v : next[std::size_t(u)])
        if (!seen[std::size_t(v)] && (isTread(v) || isFloor(v))) {
          seen[std::size_t(v)] = true;
          if (isTread(v)) q.push(v);  // a run goes on through treads only
        }
    }
    return seen;
  };
  std::vector<bool> stair(std::size_t(n), false);
  for (int f0 = 0; f0 < n; ++f0) {
    if (!isFloor(f0)) continue;
    const std::vector<bool> above = reach(f0, up);
    for (int f1 = 0; f1 < n; ++f1) {
      if (!isFloor(f1) || !above[std::size_t(f1)] ||
          patches[std::size_t(f1)].z - patches[std::size_t(f0)].z < assets::kStairMinClimb)
        continue;
      const std::vector<bool> below = reach(f1, down);
      int treads = 0;
      for (int t = 0; t < n; ++t) treads += isTread(t) && above[std::size_t(t)] && below[std::size_t(t)];
      if (treads < 3) continue;
      for (int t = 0; t < n; ++t)
        if (isTread(t) && above[std::size_t(t)] && below[std::size_t(t)]) stair[std::size_t(t)] = true;
    }
  }
  for (int t = 0; t < n; ++t)
    if (stair[std::size_t(t)])
      for (std::size_t tri : patches[std::size_t(t)].triangles) out[tri] = true;
  return out;
}

float schematicStairRise(const assets::Scene& scene) {
  const int stairs = scene.categoryId("stairs");
  if (stairs <= 0 || scene.triangle_object.empty()) return 0.0f;
  // Per stairs object: its level faces by height (1 cm bins), area and area-weighted height.
  std::map<int, std::map<int, std::pair<float, float>>> faces;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    if (scene.categoryOfTriangle(t) != stairs || scene.faceNormal(t).z() <= 0.97f) continue;
    const auto& tri = scene.triangles[t];
    const Vec3 &a = scene.positions[std::size_t(tri[0])], &b = scene.positions[std::size_t(tri[1])],
               &c = scene.positions[std::size_t(tri[2])];
    const float z = (a.z() + b.z() + c.z()) / 3, area = 0.5f * (b - a).cross(c - a).norm();
    auto& [sum_area, sum_z] = faces[scene.triangle_object[t]][int(std::lround(z * 100))];
    sum_area += area, sum_z += area * z;
  }
  float rise = 0.0f;
  for (const auto& [object, by_height] : faces) {
    std::vector<float> treads;
    for (const auto& [bin, sums] : by_height)
      if (sums.first >= 0.05f) treads.push_back(sums.second / sums.first);
    std::map<int, int> seen;  // rise (cm) -> how often
    for (std::size_t k = 1; k < treads.size(); ++k) ++seen[int(std::lround((treads[k] - treads[k - 1]) * 100))];
    int best = 0, count = 0;
    for (const auto& [r, n] : seen)
      if (n > count) best = r, count = n;
    const float drawn = float(best) / 100.0f;
    if (count >= 3 && drawn > assets::kStairRiseMax + 0.005f && drawn <= assets::kStairDrawnRiseMax)
      rise = std::max(rise, drawn);
  }
  return rise;
}

}  // namespace emnav::sim
