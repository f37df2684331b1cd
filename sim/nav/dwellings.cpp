#include "sim/nav/dwellings.h"

#include "assets/room_types.h"

#include <algorithm>
#include <array>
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

// Does a stair or ramp arrive in room r: a point of one of its walkable faces (the centroid,
// or a corner pushed 0.1 m out from it: the top tread meets the floor above at its edge) in
// the room's outline, the room's floor at most 0.5 m under the face or 0.3 m over it? Its
// box grown would reach through a party wall into the next house's room.
bool arrivesIn(const assets::Region& r, const std::vector<std::array<Vec3, 3>>& faces) {
  for (const auto& f : faces) {
    const Vec3 c = (f[0] + f[1] + f[2]) / 3.0f;
    if (r.floor_z < c.z() - 0.5f || r.floor_z > c.z() + 0.3f) continue;
    if (r.contains(assets::Vec2(c.x(), c.y()))) return true;
    for (const Vec3& p : f) {
      const assets::Vec2 d(p.x() - c.x(), p.y() - c.y());
      const float len = d.norm();
      if (len > 1e-6f && r.contains(assets::Vec2(assets::Vec2(p.x(), p.y()) + 0.1f * d / len))) return true;
    }
  }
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

// Rooms joined through doors, stairs and ramps: each group ascending, by its smallest room.
std::vector<std::vector<int>> doorGroups(const std::vector<std::vector<int>>& doors) {
  std::vector<int> group(doors.size(), -1);
  std::vector<std::vector<int>> out;
  for (std::size_t r = 0; r < doors.size(); ++r) {
    if (group[r] >= 0) continue;
    out.emplace_back();
    std::queue<int> q;
    q.push(int(r)), group[r] = int(out.size()) - 1;
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      out.back().push_back(u);
      for (int v : doors[std::size_t(u)])
        if (group[std::size_t(v)] < 0) group[std::size_t(v)] = group[r], q.push(v);
    }
    std::sort(out.back().begin(), out.back().end());
  }
  return out;
}

// Does a group of rooms make a home: a room to live or sleep in, and one to wash in?
bool isHome(const assets::Scene& scene, const std::vector<int>& rooms) {
  bool live = false, wash = false;
  for (int r : rooms) {
    const std::string& label = scene.regions[std::size_t(r)].label;
    live = live || label == "living room" || label == "bedroom";
    wash = wash || label == "bathroom" || label == "toilet";
  }
  return live && wash;
}

}  // namespace

std::vector<std::vector<int>> roomDoors(const assets::Scene& scene) {
  const std::size_t n = scene.regions.size();
  std::vector<std::set<int>> adj(n);
  const int door = scene.categoryId("door"), stairs = scene.categoryId("stairs"), ramp = scene.categoryId("ramp");
  auto climbs = [&](int cat) { return (cat == stairs && stairs >= 0) || (cat == ramp && ramp >= 0); };
  // Stairs' and ramps' walkable faces, per object.
  std::map<int, std::vector<std::array<Vec3, 3>>> walkable;
  for (std::size_t t = 0; t < scene.triangles.size() && t < scene.triangle_object.size(); ++t) {
    const int obj = scene.triangle_object[t];
    if (obj <= 0 || !climbs(scene.objects[std::size_t(obj - 1)].category) || scene.faceNormal(t).z() < 0.7f) continue;
    const auto& tri = scene.triangles[t];
    walkable[obj].push_back({scene.positions[std::size_t(tri[0])], scene.positions[std::size_t(tri[1])],
                             scene.positions[std::size_t(tri[2])]});
  }
  for (const auto& [id, box] : objectBoxes(scene)) {
    const int cat = scene.objects[std::size_t(id - 1)].category;
    const bool climb = climbs(cat);
    if (!climb && !(cat == door && door >= 0)) continue;
    std::vector<int> touched;
    for (std::size_t r = 0; r < n; ++r) {
      const auto& reg = scene.regions[r];
      // A door joins the rooms whose floor it stands on, on either face; a stair the rooms it
      // arrives in, at its foot and its top.
      if (climb ? walkable.count(id) && arrivesIn(reg, walkable.at(id))
                : std::abs(reg.floor_z - box.min.z()) < 0.5f && onEitherFace(reg, box))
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
  // The file's own grouping (IfcZone), where two or more of its groups are homes.
  std::map<std::string, std::vector<int>> zones;
  for (std::size_t r = 0; r < n; ++r)
    if (!scene.regions[r].zone.empty()) zones[scene.regions[r].zone].push_back(int(r));
  std::vector<std::vector<int>> zoned;
  for (auto& [name, rooms] : zones)
    if (isHome(scene, rooms)) zoned.push_back(std::move(rooms));
  if (zoned.size() >= 2) {
    std::sort(zoned.begin(), zoned.end());  // by their smallest room
    return zoned;
  }
  std::vector<int> kitchens;
  for (std::size_t r = 0; r < n; ++r)
    if (scene.regions[r].label == "kitchen") kitchens.push_back(int(r));
  const auto doors = roomDoors(scene);
  if (kitchens.size() < 2) {
    // Kitchens may go unnamed (a kitchenette in the living room): then homes are the groups
    // of rooms doors join where two or more are homes, each with a room to live or sleep in
    // and one to wash in (a terrace's maisonettes, entered each from outside).
    std::vector<std::vector<int>> homes;
    for (auto& group : doorGroups(doors))
      if (isHome(scene, group)) homes.push_back(std::move(group));
    if (homes.size() >= 2) return homes;
    std::vector<int> all(n);
    for (std::size_t r = 0; r < n; ++r) all[r] = int(r);
    return {all};
  }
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
    if (!assets::isCirculationLabel(scene.regions[r].label)) continue;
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
