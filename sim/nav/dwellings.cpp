#include "sim/nav/dwellings.h"

#include "assets/room_types.h"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

namespace emnav::sim {
namespace {

// Each object's bounding box, from its triangles.
std::map<int, assets::Aabb> objectBoxes(const assets::Scene& scene) {
  std::map<int, assets::Aabb> out;
  for (std::size_t t = 0; t < scene.triangles.size() && t < scene.triangle_object.size(); ++t) {
    const int obj = scene.triangle_object[t];
    if (obj <= 0) continue;
    for (int k = 0; k < 3; ++k) out[obj].extend(scene.positions[std::size_t(scene.triangles[t][k])]);
  }
  return out;
}

// Does room r's outline reach into the box's footprint (sampled on a 5 x 5 grid)?
bool reaches(const assets::Region& r, const Vec3& lo, const Vec3& hi) {
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      if (r.contains(
              assets::Vec2(lo.x() + (hi.x() - lo.x()) * float(i) / 4, lo.y() + (hi.y() - lo.y()) * float(j) / 4)))
        return true;
  return false;
}

// Is room r on either face of a door: a point 0.3 m out from the door's box across its thin
// side (the wall's normal), at a third, half and two thirds of its width? A wide door at a
// corner does not reach into the room round the corner, as a grown box would.
bool onEitherFace(const assets::Region& r, const assets::Aabb& b) {
  const Vec3 size = b.max - b.min, c = 0.5f * (b.min + b.max);
  const bool across_x = size.x() < size.y();  // the wall runs along y
  const float out = 0.5f * (across_x ? size.x() : size.y()) + 0.3f, width = across_x ? size.y() : size.x();
  for (float side : {-1.0f, 1.0f})
    for (float f : {-1.0f / 6, 0.0f, 1.0f / 6}) {
      const assets::Vec2 p = across_x ? assets::Vec2(c.x() + side * out, c.y() + f * width)
                                      : assets::Vec2(c.x() + f * width, c.y() + side * out);
      if (r.contains(p)) return true;
    }
  return false;
}

bool isCirculation(const std::string& label) {
  static const std::set<std::string> kinds = {"hallway", "landing", "stairs", "corridor", "lobby", "entryway"};
  return kinds.count(label) > 0;
}

}  // namespace

std::vector<std::vector<int>> roomDoors(const assets::Scene& scene) {
  const std::size_t n = scene.regions.size();
  std::vector<std::set<int>> adj(n);
  const int door = scene.categoryId("door"), stairs = scene.categoryId("stairs"), ramp = scene.categoryId("ramp");
  for (const auto& [id, box] : objectBoxes(scene)) {
    const int cat = scene.objects[std::size_t(id - 1)].category;
    const bool climbs = (cat == stairs && stairs >= 0) || (cat == ramp && ramp >= 0);
    if (!climbs && !(cat == door && door >= 0)) continue;
    const Vec3 grow(0.4f, 0.4f, 0.0f);
    std::vector<int> touched;
    for (std::size_t r = 0; r < n; ++r) {
      const auto& reg = scene.regions[r];
      // A door joins the rooms whose floor it stands on; a stair the rooms at its foot and top.
      const bool at_height = climbs ? reg.floor_z >= box.min.z() - 0.5f && reg.floor_z <= box.max.z() + 0.5f
                                    : std::abs(reg.floor_z - box.min.z()) < 0.5f;
      if (at_height && (climbs ? reaches(reg, box.min - grow, box.max + grow) : onEitherFace(reg, box)))
        touched.push_back(int(r));
    }
    for (int a : touched)
      for (int b : touched)
        if (a != b) adj[std::size_t(a)].insert(b);
  }
  std::vector<std::vector<int>> out(n);
  for (std::size_t r = 0; r < n; ++r) out[r].assign(adj[r].begin(), adj[r].end());
  return out;
}

std::vector<std::vector<int>> findDwellings(const assets::Scene& scene) {
  const std::size_t n = scene.regions.size();
  std::vector<int> kitchens;
  for (std::size_t r = 0; r < n; ++r)
    if (scene.regions[r].label == "kitchen") kitchens.push_back(int(r));
  if (kitchens.size() < 2) {
    std::vector<int> all(n);
    for (std::size_t r = 0; r < n; ++r) all[r] = int(r);
    return {all};
  }
  const auto doors = roomDoors(scene);
  // Multi-source breadth-first search from the kitchens: each room's nearest kitchen(s).
  std::vector<int> dist(n, -1), owner(n, -1);
  std::queue<int> q;
  for (std::size_t k = 0; k < kitchens.size(); ++k) {
    dist[std::size_t(kitchens[k])] = 0, owner[std::size_t(kitchens[k])] = int(k);
    q.push(kitchens[k]);
  }
  constexpr int kTie = -2;
  while (!q.empty()) {
    const int u = q.front();
    q.pop();
    for (int v : doors[std::size_t(u)]) {
      if (dist[std::size_t(v)] < 0) {
        dist[std::size_t(v)] = dist[std::size_t(u)] + 1, owner[std::size_t(v)] = owner[std::size_t(u)];
        q.push(v);
      } else if (dist[std::size_t(v)] == dist[std::size_t(u)] + 1 && owner[std::size_t(v)] != owner[std::size_t(u)]) {
        owner[std::size_t(v)] = kTie;
      }
    }
  }
  // Circulation rooms whose doors lead into two dwellings are common space.
  std::vector<int> unit = owner;
  for (std::size_t r = 0; r < n; ++r) {
    if (!isCirculation(scene.regions[r].label)) continue;
    std::set<int> into;
    for (int v : doors[r])
      if (owner[std::size_t(v)] >= 0) into.insert(owner[std::size_t(v)]);
    if (into.size() >= 2) unit[r] = kTie;
  }
  std::vector<std::vector<int>> out(kitchens.size());
  for (std::size_t r = 0; r < n; ++r)
    if (unit[r] >= 0) out[std::size_t(unit[r])].push_back(int(r));
  return out;
}

nlohmann::json unitStats(const assets::Scene& scene, const NavGraph& g,
                         const std::vector<std::vector<int>>& dwellings) {
  std::vector<int> unit_of(scene.regions.size(), -1);
  for (std::size_t u = 0; u < dwellings.size(); ++u)
    for (int r : dwellings[u]) unit_of[std::size_t(r)] = int(u);
  std::vector<std::map<int, int>> per_comp(dwellings.size());
  std::vector<int> nodes(dwellings.size(), 0);
  for (int i = 0; i < g.size(); ++i) {
    const int room = g.node(i).room;
    // A single dwelling holds every node, also those in no room (a landing the rooms miss).
    const int u = dwellings.size() == 1 ? 0 : room >= 0 && room < int(unit_of.size()) ? unit_of[std::size_t(room)] : -1;
    if (u < 0) continue;
    ++nodes[std::size_t(u)], ++per_comp[std::size_t(u)][g.component(i)];
  }
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t u = 0; u < dwellings.size(); ++u) {
    int best = 0;
    for (const auto& [c, k] : per_comp[u]) best = std::max(best, k);
    nlohmann::json rooms = nlohmann::json::array();
    for (int r : dwellings[u]) rooms.push_back(scene.regions[std::size_t(r)].name);
    out.push_back({{"rooms", rooms},
                   {"nodes", nodes[u]},
                   {"largest_share", nodes[u] > 0 ? double(best) / double(nodes[u]) : 0.0}});
  }
  return out;
}

}  // namespace emnav::sim
