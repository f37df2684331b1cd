#include "sim/nav/graph_audit.h"

#include "assets/plan_grid.h"
#include "assets/room_types.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace emnav::sim {
namespace {

using assets::Vec2;

// Möller-Trumbore, segment p->q against triangle abc.
bool segmentHits(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = d.cross(e2);
  const float det = e1.dot(h);
  if (std::abs(det) < 1e-9f) return false;
  const float inv = 1.0f / det;
  const Vec3 s = p - a;
  const float u = inv * s.dot(h);
  if (u < 0 || u > 1) return false;
  const Vec3 qv = s.cross(e1);
  const float v = inv * d.dot(qv);
  if (v < 0 || u + v > 1) return false;
  const float t = inv * e2.dot(qv);
  return t > 0 && t < 1;
}

}  // namespace

GraphAudit auditGraph(const assets::Scene& scene, const NavGraph& graph, float reach) {
  GraphAudit out;

  // Coverage. Furniture: triangles of objects other than the building's own parts, between
  // 5 cm and 1.8 m above the floor of the room they stand over.
  const float cell = 0.1f;
  std::vector<int> structural;
  for (const char* c : {"wall", "floor", "ceiling", "door", "window", "stairs", "rug"})
    if (scene.categoryId(c) >= 0) structural.push_back(scene.categoryId(c));
  for (const auto& r : scene.regions) {
    const auto* type = assets::roomTypeOfLabel(r.label);
    if (type && type->outdoor) continue;
    Vec2 lo = r.polygon[0], hi = r.polygon[0];
    for (const Vec2& p : r.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const assets::PlanGrid g = assets::PlanGrid::covering(lo, hi, cell, 0);
    std::vector<std::uint8_t> room(g.size(), 0), blocked(g.size(), 0);
    assets::fillPolygon(g, r.polygon, room);
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      if (std::find(structural.begin(), structural.end(), scene.categoryOfTriangle(t)) != structural.end()) continue;
      const Vec3 a = scene.positions[std::size_t(scene.triangles[t][0])];
      const Vec3 b = scene.positions[std::size_t(scene.triangles[t][1])];
      const Vec3 c = scene.positions[std::size_t(scene.triangles[t][2])];
      const float zlo = std::min({a.z(), b.z(), c.z()}) - r.floor_z, zhi = std::max({a.z(), b.z(), c.z()}) - r.floor_z;
      if (zhi < 0.05f || zlo > 1.8f) continue;
      assets::fillPolygon(g, {Vec2(a.x(), a.y()), Vec2(b.x(), b.y()), Vec2(c.x(), c.y())}, blocked);
    }
    std::vector<Vec2> near;  // nodes on this floor
    for (const auto& n : graph.nodes()) {
      const Vec3 f = n.floorPoint();
      if (std::abs(f.z() - r.floor_z) < 0.5f) near.emplace_back(f.x(), f.y());
    }
    const double cell_area = g.cellArea();
    double area = 0, covered = 0;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const std::size_t i = g.index(x, y);
        if (!room[i]) continue;
        const Vec2 p = g.centre(x, y);
        const bool free = !blocked[i];
        const bool hit = std::any_of(near.begin(), near.end(),
                                     [&](const Vec2& n) { return (n - p).squaredNorm() <= reach * reach; });
        area += cell_area;
        covered += hit ? cell_area : 0.0;
        out.free_area += free ? cell_area : 0.0;
        out.free_covered_area += free && hit ? cell_area : 0.0;
      }
    out.indoor_area += area;
    out.covered_area += covered;
    if (area > 0 && covered < 0.5 * area) out.uncovered_rooms.push_back(r.name);
  }

  // Edges through walls.
  struct Tri {
    Vec3 a, b, c;
    assets::Aabb box;
  };
  std::vector<Tri> walls;
  const int wall_category = scene.categoryId("wall");
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    if (wall_category < 0 || scene.categoryOfTriangle(t) != wall_category) continue;
    Tri w{scene.positions[std::size_t(scene.triangles[t][0])],
          scene.positions[std::size_t(scene.triangles[t][1])],
          scene.positions[std::size_t(scene.triangles[t][2])],
          {}};
    w.box.extend(w.a), w.box.extend(w.b), w.box.extend(w.c);
    walls.push_back(w);
  }
  out.wall_triangles = walls.size();
  for (const auto& e : graph.edges()) {
    ++out.edges_checked;
    for (float h : {0.3f, 1.0f, 1.5f}) {
      const Vec3 p = graph.node(e.a).floorPoint() + Vec3(0, 0, h), q = graph.node(e.b).floorPoint() + Vec3(0, 0, h);
      const Vec3 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
      const bool hit = std::any_of(walls.begin(), walls.end(), [&](const Tri& w) {
        return (w.box.min.array() <= hi.array()).all() && (lo.array() <= w.box.max.array()).all() &&
               segmentHits(p, q, w.a, w.b, w.c);
      });
      if (hit) {
        out.crossings.push_back({e.a, e.b, h});
        break;
      }
    }
  }

  // Components, largest first, with a reason for each island.
  std::vector<GraphComponentInfo> comps(std::size_t(graph.componentCount()));
  std::vector<std::set<int>> levels(comps.size()), rooms(comps.size());
  for (int i = 0; i < graph.size(); ++i) {
    const auto c = std::size_t(graph.component(i));
    ++comps[c].nodes;
    levels[c].insert(graph.node(i).floor);
    if (graph.node(i).room >= 0) rooms[c].insert(graph.node(i).room);
  }
  for (std::size_t c = 0; c < comps.size(); ++c) {
    comps[c].levels.assign(levels[c].begin(), levels[c].end());
    comps[c].rooms.assign(rooms[c].begin(), rooms[c].end());
  }
  std::stable_sort(comps.begin(), comps.end(), [](const auto& a, const auto& b) { return a.nodes > b.nodes; });
  const int stairs = scene.categoryId("stairs");
  const bool has_stairs = stairs >= 0 && std::any_of(scene.objects.begin(), scene.objects.end(),
                                                     [&](const auto& o) { return o.category == stairs; });
  for (std::size_t c = 1; c < comps.size(); ++c) {
    std::vector<int> shared;
    std::set_intersection(comps[c].levels.begin(), comps[c].levels.end(), comps[0].levels.begin(),
                          comps[0].levels.end(), std::back_inserter(shared));
    if (shared.empty())
      comps[c].reason = has_stairs ? "a level of its own: no edge climbs the stairs to it"
                                   : "a level of its own, and the scene has no stairs";
    else
      comps[c].reason =
          "on a level the largest component also covers, but cut off from it (a passage too narrow "
          "for the agent, or blocked)";
  }
  out.components = std::move(comps);
  return out;
}

}  // namespace emnav::sim
