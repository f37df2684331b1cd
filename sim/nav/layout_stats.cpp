#include "sim/nav/layout_stats.h"

#include "assets/room_types.h"
#include "sim/nav/dwellings.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace emnav::sim {
namespace {

// Four corners of 90° once vertices on a straight line (within 2°) are dropped.
bool isRectangle(const std::vector<assets::Vec2>& poly) {
  const std::size_t n = poly.size();
  std::vector<assets::Vec2> corners;
  for (std::size_t i = 0; i < n; ++i) {
    const assets::Vec2 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    const assets::Vec2 u = (b - a), v = (c - b);
    if (u.norm() < 1e-4f || v.norm() < 1e-4f) continue;
    const float turn = std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
    if (turn > 2.0f * float(M_PI) / 180.0f) corners.push_back(b);
  }
  if (corners.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const assets::Vec2 u = corners[i] - corners[(i + 3) % 4], v = corners[(i + 1) % 4] - corners[i];
    const float cos = std::abs(u.normalized().dot(v.normalized()));
    if (cos > std::sin(5.0f * float(M_PI) / 180.0f)) return false;
  }
  return true;
}

}  // namespace

LayoutStats layoutStats(const assets::Scene& scene, const NavGraph& graph) {
  LayoutStats s;
  const auto doors = roomDoors(scene);
  // Open links: graph edges between nodes of two rooms no door or stair of the file joins.
  std::vector<int> room_of(std::size_t(graph.size()), -1);
  for (int i = 0; i < graph.size(); ++i)
    room_of[std::size_t(i)] = scene.regionAt(graph.node(i).floorPoint() + Vec3(0, 0, 0.5f));
  std::vector<std::set<int>> open(scene.regions.size());
  for (const auto& e : graph.edges()) {
    const int a = room_of[std::size_t(e.a)], b = room_of[std::size_t(e.b)];
    if (a < 0 || b < 0 || a == b) continue;
    // An edge straight through a third room (through two doors in a line) links neither.
    bool third = false;
    const Vec3 p = graph.node(e.a).floorPoint(), q = graph.node(e.b).floorPoint();
    for (int k = 1; k < 8 && !third; ++k) {
      const int r = scene.regionAt(p + (q - p) * (float(k) / 8.0f) + Vec3(0, 0, 0.5f));
      third = r >= 0 && r != a && r != b;
    }
    if (third) continue;
    const auto& da = doors[std::size_t(a)];
    if (std::find(da.begin(), da.end(), b) != da.end()) continue;
    open[std::size_t(a)].insert(b), open[std::size_t(b)].insert(a);
  }
  std::set<int> levels;
  for (std::size_t r = 0; r < scene.regions.size(); ++r) {
    const auto& reg = scene.regions[r];
    const assets::RoomType* t = assets::roomTypeOfLabel(reg.label);
    if (t && t->outdoor) {
      ++s.outdoor_rooms;
      continue;
    }
    if (reg.label == "stairs") {
      ++s.stairs_rooms;
      continue;
    }
    const double area = reg.area();
    if (area < 1.0) continue;
    LayoutRoom room;
    room.label = reg.label.empty() ? "unknown" : reg.label, room.level = reg.level, room.area = area;
    room.rectangular = isRectangle(reg.polygon);
    room.doors = int(doors[r].size());
    for (int o : open[r])
      room.open_plan = room.open_plan || (!assets::isCirculationLabel(reg.label) &&
                                          !assets::isCirculationLabel(scene.regions[std::size_t(o)].label));
    s.indoor_area += area;
    if (room.open_plan) s.open_plan_area += area;
    if (area >= 4.0) levels.insert(reg.level);
    s.rooms.push_back(room);
  }
  s.storeys = int(levels.size());
  return s;
}

nlohmann::json toJson(const LayoutStats& s) {
  nlohmann::json rooms = nlohmann::json::array();
  for (const auto& r : s.rooms)
    rooms.push_back({{"label", r.label},
                     {"level", r.level},
                     {"area", r.area},
                     {"rectangular", r.rectangular},
                     {"doors", r.doors},
                     {"open_plan", r.open_plan}});
  return {{"storeys", s.storeys},           {"rooms", rooms},
          {"stairs_rooms", s.stairs_rooms}, {"outdoor_rooms", s.outdoor_rooms},
          {"indoor_area", s.indoor_area},   {"open_plan_area", s.open_plan_area}};
}

}  // namespace emnav::sim
