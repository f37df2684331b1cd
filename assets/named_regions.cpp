#include "assets/named_regions.h"

#include "assets/node_names.h"
#include "assets/polygon_tess.h"
#include "assets/room_types.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

namespace emnav::assets {
namespace {

using Key = std::pair<long long, long long>;  // a plan point on a 1 mm grid

Key keyOf(const Vec3& p) { return {std::llround(p.x() * 1000.0), std::llround(p.y() * 1000.0)}; }

// Drops vertices on a straight line between their neighbours (a floor split into many
// triangles has many).
std::vector<Vec2> withoutCollinear(const std::vector<Vec2>& poly) {
  std::vector<Vec2> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    const float cross = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    if (std::abs(cross) > 1e-6f * std::max(1.0f, (c - a).squaredNorm())) out.push_back(b);
  }
  return out;
}

}  // namespace

std::string roomNameOfNode(const std::string& node_name) {
  std::string lower;
  for (char c : node_name) lower += char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* prefix : {"room", "floor"}) {
    const std::size_t n = std::char_traits<char>::length(prefix);
    if (lower.size() > n + 1 && lower.compare(0, n, prefix) == 0 &&
        (lower[n] == '_' || lower[n] == '-' || lower[n] == ' ')) {
      // "floor_0" (an object named by its category) and "Floor_Mesh" name no room.
      const std::string rest = node_name.substr(n + 1);
      return categoryFromNodeName(rest).empty() ? "" : rest;
    }
  }
  return "";
}

std::vector<Vec2> floorOutline(const std::vector<std::array<Vec3, 3>>& triangles, float* floor_z, float* top_z) {
  float lowest = INFINITY, top = -INFINITY;
  std::vector<const std::array<Vec3, 3>*> flat;
  for (const auto& t : triangles) {
    for (const Vec3& p : t) top = std::max(top, p.z());
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const float len = n.norm();
    if (!(len > 1e-9f) || std::abs(n.z()) < 0.9f * len) continue;  // not horizontal (within 25 degrees)
    flat.push_back(&t);
    lowest = std::min({lowest, t[0].z(), t[1].z(), t[2].z()});
  }
  if (top_z) *top_z = top;
  if (flat.empty()) return {};
  if (floor_z) *floor_z = lowest;
  // Directed edges of the low horizontal triangles, each turned counter-clockwise in plan:
  // an edge whose reverse is absent lies on the outline.
  std::map<Key, Vec2> point;
  std::set<std::pair<Key, Key>> edges;
  for (const auto* t : flat) {
    if (std::max({(*t)[0].z(), (*t)[1].z(), (*t)[2].z()}) > lowest + 0.05f) continue;
    Key k[3];
    for (int i = 0; i < 3; ++i) k[i] = keyOf((*t)[i]), point[k[i]] = Vec2((*t)[i].x(), (*t)[i].y());
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue;
    std::vector<Vec2> tri = {point[k[0]], point[k[1]], point[k[2]]};
    if (signedArea(tri) < 0) std::swap(k[1], k[2]);
    for (int i = 0; i < 3; ++i) edges.insert({k[i], k[(i + 1) % 3]});
  }
  std::multimap<Key, Key> next;
  for (const auto& [a, b] : edges)
    if (!edges.count({b, a})) next.emplace(a, b);
  // Follow the outline edges into loops; keep the largest.
  std::vector<Vec2> best;
  double best_area = 0;
  while (!next.empty()) {
    auto it = next.begin();
    const Key start = it->first;
    std::vector<Vec2> loop;
    Key at = start;
    while (it != next.end()) {
      loop.push_back(point[at]);
      const Key to = it->second;
      next.erase(it);
      at = to;
      if (at == start) break;
      it = next.find(at);
    }
    const double a = signedArea(loop);
    if (at == start && a > best_area) best_area = a, best = loop;
  }
  return best.size() >= 3 ? withoutCollinear(best) : best;
}

void addRoomRegions(Scene& scene, const std::vector<RoomOutline>& rooms, std::vector<std::string>* warnings) {
  std::vector<const RoomOutline*> found;
  for (const RoomOutline& room : rooms) {
    Region probe;
    probe.polygon = room.polygon;
    if (room.polygon.size() < 3 || probe.area() < 0.25f) {
      if (warnings)
        warnings->push_back(scene.source + ": room '" + room.name +
                            "': no floor outline of 0.25 m² or more; not a region");
      continue;
    }
    found.push_back(&room);
  }
  // Levels: distinct floor heights, a new level where the next floor is 1 m or more higher.
  std::vector<float> heights;
  for (const auto* f : found) heights.push_back(f->floor_z);
  std::sort(heights.begin(), heights.end());
  std::vector<float> level_start;
  for (float h : heights)
    if (level_start.empty() || h >= level_start.back() + 1.0f) level_start.push_back(h);
  std::map<std::string, int> used;
  for (const auto& r : scene.regions) ++used[r.name];
  for (const auto* f : found) {
    Region r;
    r.id = int(scene.regions.size());
    r.label = roomLabelFromName(f->name);
    if (f->external && (r.label.empty() || !roomTypeOfLabel(r.label)->outdoor)) r.label = "outdoor";
    if (r.label.empty()) r.label = "unknown";
    std::string name = f->name.empty() ? r.label : f->name;
    const int n = used[name]++;
    r.name = n == 0 ? name : name + "_" + std::to_string(n + 1);
    r.level = int(std::upper_bound(level_start.begin(), level_start.end(), f->floor_z) - level_start.begin()) - 1;
    r.floor_z = f->floor_z;
    if (f->height > 0) r.height = f->height;
    r.polygon = f->polygon;
    r.zone = f->zone;
    scene.regions.push_back(std::move(r));
  }
}

void addNamedRegions(Scene& scene, const std::vector<RegionShape>& shapes, std::vector<std::string>* warnings) {
  std::vector<RoomOutline> rooms;
  for (const RegionShape& s : shapes) {
    RoomOutline room;
    room.name = s.name;
    room.external = s.external;
    room.zone = s.zone;
    float top_z = 0;
    room.polygon = floorOutline(s.triangles, &room.floor_z, &top_z);
    if (s.volume && top_z > room.floor_z + 1.0f) room.height = top_z - room.floor_z;
    rooms.push_back(std::move(room));
  }
  addRoomRegions(scene, rooms, warnings);
}

}  // namespace emnav::assets
