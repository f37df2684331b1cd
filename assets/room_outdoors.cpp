#include "assets/room_outdoors.h"

#include "assets/furniture_categories.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace emnav::assets {

namespace {

constexpr float kHeadroom = 0.5f;   // above the floor: overhead from here up (an attic's roof comes low)
constexpr float kSightline = 1.6f;  // above the floor: over parapets and railings (1.1 m), under lintels
constexpr float kFar = 40.0f;       // a sightline longer than this has left the building

// The triangles of the building: not furniture, plants or lamps.
std::vector<char> buildingTriangles(const Scene& s) {
  std::vector<char> part(s.categories.size(), 1);
  const auto& furniture = furnitureCategoryNames();
  for (std::size_t c = 0; c < s.categories.size(); ++c)
    part[c] = s.categories[c] != "furniture" &&
              std::find(furniture.begin(), furniture.end(), s.categories[c]) == furniture.end();
  std::vector<char> is(s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) is[t] = part[std::size_t(s.categoryOfTriangle(t))];
  return is;
}

// Points on the room's floor, about 16 of them on a grid, at least 0.3 m inside its outline.
std::vector<Vec2> floorSamples(const Region& r) {
  Vec2 lo = r.polygon[0], hi = r.polygon[0];
  for (const Vec2& p : r.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const float step = std::max(0.3f, std::sqrt(std::max(r.area(), 0.01f)) / 4.0f);
  std::vector<Vec2> out;
  for (float x = lo.x() + step / 2; x < hi.x(); x += step)
    for (float y = lo.y() + step / 2; y < hi.y(); y += step) {
      const Vec2 p(x, y);
      bool inside = r.contains(p);
      for (const Vec2& d : {Vec2(0.3f, 0), Vec2(-0.3f, 0), Vec2(0, 0.3f), Vec2(0, -0.3f)})
        inside = inside && r.contains(Vec2(p + d));
      if (inside) out.push_back(p);
    }
  return out;
}

// Something of the building above (x, y) between `z0` and `z0 + kFar`.
bool covered(const Scene& s, const std::vector<char>& building, const Vec2& p, float z0) {
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (!building[t]) continue;
    const Vec3 &a = s.positions[std::size_t(s.triangles[t][0])], &b = s.positions[std::size_t(s.triangles[t][1])],
               &c = s.positions[std::size_t(s.triangles[t][2])];
    if (std::max({a.z(), b.z(), c.z()}) < z0) continue;
    if (p.x() < std::min({a.x(), b.x(), c.x()}) || p.x() > std::max({a.x(), b.x(), c.x()}) ||
        p.y() < std::min({a.y(), b.y(), c.y()}) || p.y() > std::max({a.y(), b.y(), c.y()}))
      continue;
    const float d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(d) < 1e-9f) continue;  // seen edge on: a wall, not a roof
    const float u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / d;
    const float v = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / d;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const float z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
    if (z >= z0 && z <= z0 + kFar) return true;
  }
  return false;
}

// A level sightline from `o` along `dir` meets the building within kFar (Moller-Trumbore).
bool meetsWall(const Scene& s, const std::vector<char>& building, const Vec3& o, const Vec3& dir) {
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    if (!building[t]) continue;
    const Vec3 &a = s.positions[std::size_t(s.triangles[t][0])], &b = s.positions[std::size_t(s.triangles[t][1])],
               &c = s.positions[std::size_t(s.triangles[t][2])];
    if (std::max({a.z(), b.z(), c.z()}) < o.z() || std::min({a.z(), b.z(), c.z()}) > o.z()) continue;
    const Vec3 e1 = b - a, e2 = c - a, q = dir.cross(e2);
    const float det = e1.dot(q);
    if (std::abs(det) < 1e-9f) continue;
    const Vec3 w = o - a;
    const float u = w.dot(q) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 r = w.cross(e1);
    const float v = dir.dot(r) / det;
    if (v < 0 || u + v > 1) continue;
    const float dist = e2.dot(r) / det;
    if (dist > 0.05f && dist < kFar) return true;
  }
  return false;
}

}  // namespace

bool isOutdoors(const Scene& scene, int region) {
  const Region& r = scene.regions[std::size_t(region)];
  if (r.polygon.size() < 3) return false;
  const std::vector<Vec2> samples = floorSamples(r);
  if (samples.empty()) return false;
  const std::vector<char> building = buildingTriangles(scene);
  std::size_t open = 0;
  for (const Vec2& p : samples) open += !covered(scene, building, p, r.floor_z + kHeadroom);
  if (2 * open <= samples.size()) return false;
  // The sightlines from the sample nearest the samples' mean.
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : samples) mean += p / float(samples.size());
  const Vec2 mid = *std::min_element(samples.begin(), samples.end(), [&](const Vec2& a, const Vec2& b) {
    return (a - mean).squaredNorm() < (b - mean).squaredNorm();
  });
  const Vec3 o(mid.x(), mid.y(), r.floor_z + kSightline);
  int leaving = 0;
  for (int k = 0; k < 8; ++k) {
    const float a = float(k) * float(M_PI) / 4.0f + 0.1f;  // off the axes walls are drawn on
    leaving += !meetsWall(scene, building, o, Vec3(std::cos(a), std::sin(a), 0));
  }
  return leaving >= 3;
}

}  // namespace emnav::assets
