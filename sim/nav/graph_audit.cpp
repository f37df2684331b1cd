#include "sim/nav/graph_audit.h"

#include "assets/plan_grid.h"
#include "assets/room_types.h"
#include "assets/stair_rules.h"
#include "sim/nav/dwellings.h"
#include "sim/nav/stair_detection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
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

// The floor under a sloped edge (a stair's): the scene's upward-facing triangles but walls'
// (one does not walk on a wall's top), bucketed on a plan grid so that a lookup tests only the
// few over its cell.
class FloorHeights {
 public:
  explicit FloorHeights(const assets::Scene& scene) {
    const int wall = scene.categoryId("wall");
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      if (wall >= 0 && scene.categoryOfTriangle(t) == wall) continue;
      const Vec3 &a = scene.positions[std::size_t(scene.triangles[t][0])],
                 &b = scene.positions[std::size_t(scene.triangles[t][1])],
                 &c = scene.positions[std::size_t(scene.triangles[t][2])];
      const Vec3 n = (b - a).cross(c - a);
      if (n.norm() < 1e-9f || n.z() < 0.8f * n.norm()) continue;  // within 37 degrees of level
      const int id = int(tris_.size());
      tris_.push_back({a, b, c});
      for (int x = key(std::min({a.x(), b.x(), c.x()})); x <= key(std::max({a.x(), b.x(), c.x()})); ++x)
        for (int y = key(std::min({a.y(), b.y(), c.y()})); y <= key(std::max({a.y(), b.y(), c.y()})); ++y)
          cells_[{x, y}].push_back(id);
    }
  }
  // The highest surface over (x, y) between heights lo and hi, if any.
  std::optional<float> highest(float x, float y, float lo, float hi) const {
    const auto it = cells_.find({key(x), key(y)});
    if (it == cells_.end()) return std::nullopt;
    std::optional<float> best;
    for (int id : it->second) {
      const auto& [a, b, c] = tris_[std::size_t(id)];
      const float d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (std::abs(d) < 1e-12f) continue;
      const float u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / d,
                  v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / d;
      if (u < 0 || v < 0 || u + v > 1) continue;
      const float h = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
      if (h >= lo && h <= hi && (!best || h > *best)) best = h;
    }
    return best;
  }

 private:
  static constexpr float kCell = 0.5f;
  static int key(float v) { return int(std::floor(v / kCell)); }
  std::vector<std::array<Vec3, 3>> tris_;
  std::map<std::pair<int, int>, std::vector<int>> cells_;
};

// Whether a walk through doors (and stairs) leads from any of `from`'s rooms to one of `to`'s;
// true when it cannot be told (no rooms, no doors in the file).
bool doorsLeadTo(const std::vector<std::vector<int>>& doors, const std::vector<int>& from, const std::vector<int>& to) {
  bool any_door = false;
  for (const auto& d : doors) any_door |= !d.empty();
  if (from.empty() || to.empty() || !any_door) return true;
  std::vector<bool> seen(doors.size(), false), target(doors.size(), false);
  for (int r : to) target[std::size_t(r)] = true;
  std::vector<int> stack;
  for (int r : from) {
    if (target[std::size_t(r)]) return true;
    seen[std::size_t(r)] = true, stack.push_back(r);
  }
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    for (int v : doors[std::size_t(u)]) {
      if (target[std::size_t(v)]) return true;
      if (!seen[std::size_t(v)]) seen[std::size_t(v)] = true, stack.push_back(v);
    }
  }
  return false;
}

// Each island's cause (components sorted largest first): in no room of a file that has rooms,
// a level of its own, with or without stairs in the scene (named, or for a mesh that names
// none, found by their geometry: stair_detection.h, looked for only when needed), or cut off on
// a shared level.
void nameIslandCauses(const assets::Scene& scene, std::vector<GraphComponentInfo>& comps) {
  const int stairs = scene.categoryId("stairs");
  const bool named_stairs = stairs >= 0 && std::any_of(scene.objects.begin(), scene.objects.end(),
                                                       [&](const auto& o) { return o.category == stairs; });
  std::optional<bool> found_stairs;
  auto hasStairs = [&] {
    if (named_stairs) return true;
    if (!found_stairs) {
      const std::vector<bool> treads = detectStairTreads(scene);
      found_stairs = std::find(treads.begin(), treads.end(), true) != treads.end();
    }
    return *found_stairs;
  };
  // The rooms' doors (dwellings.h), looked for only when needed; none known without door objects.
  std::optional<std::vector<std::vector<int>>> room_doors;
  auto doors = [&]() -> const std::vector<std::vector<int>>& {
    if (!room_doors) room_doors = roomDoors(scene);
    return *room_doors;
  };
  for (std::size_t c = 1; c < comps.size(); ++c) {
    std::vector<int> shared;
    std::set_intersection(comps[c].levels.begin(), comps[c].levels.end(), comps[0].levels.begin(),
                          comps[0].levels.end(), std::back_inserter(shared));
    if (!scene.regions.empty() && comps[c].rooms.empty())
      comps[c].reason =
          "in no room of the file: floor outside the building (under a balcony or an overhang) or one the file "
          "gives no space";
    else if (shared.empty())
      comps[c].reason = hasStairs() ? "a level of its own: no edge climbs the stairs to it"
                                    : "a level of its own, and the scene has no stairs";
    else if (!doorsLeadTo(doors(), comps[c].rooms, comps[0].rooms))
      comps[c].reason =
          "on a level the largest component also covers, but no door of the file leads from its rooms to "
          "the rest (reached from outside only)";
    else
      comps[c].reason =
          "on a level the largest component also covers, but cut off from it (a passage too narrow "
          "for the agent, or blocked)";
  }
}

// The floor along an edge from fa to fb: its ends' on a level edge; on a sloped one (a stair)
// walked from its first end every 10 cm, each step onto the highest surface at most a riser
// above the last one and at most 1 m below it, since a chord of a winding stair runs up to half
// a metre off the treads under it. The walk arrives when its last step to the other end is at
// most a riser; else it is walked from the other end, and where neither arrives (a gap in the
// treads) the straight line stands for it; `walked` says which.
constexpr float kRiser = assets::kStairDrawnRiseMax;  // the highest riser any stair is climbed at
std::vector<Vec3> floorUnderEdge(const FloorHeights& floors, const Vec3& fa, const Vec3& fb, bool& walked) {
  walked = false;
  if (std::abs(fa.z() - fb.z()) <= 0.05f) return {fa, fb};
  const int n = std::max(1, int(std::ceil((fb - fa).head<2>().norm() / 0.1f)));
  auto walk = [&](const Vec3& from, const Vec3& to) {
    std::vector<Vec3> w = {from};
    for (int k = 1; k < n; ++k) {
      Vec3 p = from + (to - from) * (float(k) / float(n));
      p.z() = floors.highest(p.x(), p.y(), w.back().z() - 1.0f, w.back().z() + kRiser).value_or(p.z());
      w.push_back(p);
    }
    w.push_back(to);
    return w;
  };
  auto arrives = [](const std::vector<Vec3>& w) { return std::abs(w[w.size() - 2].z() - w.back().z()) <= kRiser; };
  std::vector<Vec3> w = walk(fa, fb);
  if (!arrives(w)) {
    // Walked down, the highest surface within a riser can be the other flight's tread beside
    // the chord (a U stair's inner edge), where walking up from the lower end keeps to the
    // flight the chord climbs.
    w = walk(fb, fa);
    if (!arrives(w)) return {fa, fb};
    std::reverse(w.begin(), w.end());
  }
  walked = true;
  return w;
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

  // Edges through walls, and through any other geometry but doors: triangles in 1 m plan cells.
  struct Tri {
    Vec3 a, b, c;
    assets::Aabb box;
    int category = 0;
  };
  struct Index {
    std::vector<Tri> tris;
    std::map<std::pair<int, int>, std::vector<std::size_t>> cells;
    void add(const Tri& t) {
      for (int i = int(std::floor(t.box.min.x())); i <= int(std::floor(t.box.max.x())); ++i)
        for (int j = int(std::floor(t.box.min.y())); j <= int(std::floor(t.box.max.y())); ++j)
          cells[{i, j}].push_back(tris.size());
      tris.push_back(t);
    }
    int hits(const Vec3& p, const Vec3& q) const {  // the category hit, -1 for none
      const Vec3 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
      for (int i = int(std::floor(lo.x())); i <= int(std::floor(hi.x())); ++i)
        for (int j = int(std::floor(lo.y())); j <= int(std::floor(hi.y())); ++j) {
          const auto it = cells.find({i, j});
          if (it == cells.end()) continue;
          for (std::size_t k : it->second) {
            const Tri& w = tris[k];
            if ((w.box.min.array() <= hi.array()).all() && (lo.array() <= w.box.max.array()).all() &&
                segmentHits(p, q, w.a, w.b, w.c))
              return w.category;
          }
        }
      return -1;
    }
  };
  Index walls, others;
  const int wall_category = scene.categoryId("wall"), door_category = scene.categoryId("door");
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const int cat = scene.triangle_object.empty() ? 0 : scene.categoryOfTriangle(t);
    if (door_category >= 0 && cat == door_category) continue;
    Tri w{scene.positions[std::size_t(scene.triangles[t][0])],
          scene.positions[std::size_t(scene.triangles[t][1])],
          scene.positions[std::size_t(scene.triangles[t][2])],
          {},
          cat};
    w.box.extend(w.a), w.box.extend(w.b), w.box.extend(w.c);
    (wall_category >= 0 && cat == wall_category ? walls : others).add(w);
  }
  out.wall_triangles = walls.tris.size();
  const FloorHeights floors(scene);
  for (const auto& e : graph.edges()) {
    ++out.edges_checked;
    const Vec3 fa = graph.node(e.a).floorPoint(), fb = graph.node(e.b).floorPoint();
    bool walked = false;
    const std::vector<Vec3> floor = floorUnderEdge(floors, fa, fb, walked);
    // A step of the walk is checked from the higher of its two floors: the foot is lifted onto
    // the next tread before the body moves over it, so a riser drawn taller than the lowest
    // check (Allplan's schematic 0.35 m ones) is not a crossing, while anything standing on
    // the treads still is.
    auto crossing = [&](const Index& index) -> WallCrossing {
      for (float h : {0.3f, 1.0f, 1.5f})
        for (std::size_t k = 0; k + 1 < floor.size(); ++k) {
          Vec3 p = floor[k], q = floor[k + 1];
          if (walked) p.z() = q.z() = std::max(p.z(), q.z());
          if (const int c = index.hits(p + Vec3(0, 0, h), q + Vec3(0, 0, h)); c >= 0)
            return {e.a, e.b, h, scene.categories[std::size_t(c)]};
        }
      return {-1, -1, 0, ""};
    };
    if (const WallCrossing x = crossing(walls); x.a >= 0) out.crossings.push_back(x);
    if (const WallCrossing x = crossing(others); x.a >= 0) out.other_crossings.push_back(x);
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
  nameIslandCauses(scene, comps);
  out.components = std::move(comps);
  return out;
}

}  // namespace emnav::sim
