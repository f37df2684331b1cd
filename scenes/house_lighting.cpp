#include "scenes/house_lighting.h"

#include "assets/mesh_subdivide.h"
#include "scenes/wall_quad.h"

#include <algorithm>
#include <cmath>

namespace emnav::scenes {

using assets::Vec3;

const std::vector<std::string>& lightNames() {
  static const std::vector<std::string> v = {"flat", "homes"};
  return v;
}

namespace {

constexpr float kDoorClearance = 0.2f;  // wall kept between a window and a door
constexpr float kCornerClearance = 0.3f;
constexpr float kHead = 2.2f;

bool hasWindows(RoomType t) { return t != RoomType::kCloset && t != RoomType::kStairs && !isOutdoorRoom(t); }

float sillOf(RoomType t) {
  if (t == RoomType::kBathroom || t == RoomType::kToilet) return 1.5f;
  if (t == RoomType::kKitchen) return 1.05f;
  return 0.9f;
}

// The rooms beside r whose floor-to-ceiling overlaps r's (a stairwell beside an upper room too).
std::vector<Rect> neighbours(const FloorPlan& plan, const Room& r) {
  std::vector<Rect> out;
  const float z0 = r.floor_z, z1 = r.floor_z + plan.roomHeight(r);
  for (const Room& o : plan.rooms) {
    if (o.index == r.index || isOutdoorRoom(o.type)) continue;
    if (o.floor_z < z1 - 1e-3f && o.floor_z + plan.roomHeight(o) > z0 + 1e-3f) out.push_back(o.cell);
  }
  return out;
}

// The spans along room r's side that its doors take.
Stretches doorSpans(const FloorPlan& plan, const Room& r, int side) {
  Stretches out;
  for (int di : doorsOnSide(plan, r, side))
    out.push_back({plan.doors[std::size_t(di)].lo, plan.doors[std::size_t(di)].hi});
  return out;
}

// Windows centred on the free parts of one outside stretch [a, b].
void windowsOn(const Room& r, int side, float a, float b, const Stretches& doors, float floor_z,
               std::vector<Window>& out) {
  const float len = b - a;
  if (len < 1.2f) return;
  const int n = len > 4.5f ? 2 : 1;
  for (int k = 0; k < n; ++k) {
    const float c = a + len * (float(2 * k + 1) / float(2 * n));
    const float w = std::min(1.4f, len / float(n) - 0.6f);
    if (w < 0.6f) continue;
    const float lo = c - 0.5f * w, hi = c + 0.5f * w;
    bool clear = true;
    for (const auto& [d0, d1] : doors) clear = clear && (hi + kDoorClearance <= d0 || lo - kDoorClearance >= d1);
    if (clear) out.push_back({r.index, side, lo, hi, floor_z + sillOf(r.type), floor_z + kHead});
  }
}

}  // namespace

std::vector<Window> planWindows(const FloorPlan& plan) {
  std::vector<Window> out;
  const float half = 0.5f * plan.wall_thickness;
  for (const Room& r : plan.rooms) {
    if (!hasWindows(r.type)) continue;
    const std::vector<Rect> others = neighbours(plan, r);
    for (int side = 0; side < 4; ++side) {
      const Stretches doors = doorSpans(plan, r, side);
      for (auto [a, b] : untouchedStretches(r.cell, side, touchedStretches(r.cell, side, others))) {
        const bool along_x = alongX(side);
        a = std::max(a, (along_x ? r.cell.x0 : r.cell.y0) + half + kCornerClearance);
        b = std::min(b, (along_x ? r.cell.x1 : r.cell.y1) - half - kCornerClearance);
        windowsOn(r, side, a, b, doors, r.floor_z, out);
      }
    }
  }
  return out;
}

void clearWindows(const FloorPlan& plan, std::vector<Window>& windows, std::vector<std::vector<Item>>& room_items) {
  std::vector<Window> kept;
  for (const Window& w : windows) {
    const Room& r = plan.rooms[std::size_t(w.room)];
    const Rect& I = r.interior;
    const bool along_x = alongX(w.side);
    const float face = sideLine(I, w.side);
    const Vec2 n = inwardNormal(w.side);
    // Does item `it` stand against this window: within 0.3 m of its wall, across its span, up to its sill?
    auto against = [&](const Item& it) {
      const Rect& f = it.footprint;
      const float lo = along_x ? f.x0 : f.y0, hi = along_x ? f.x1 : f.y1;
      const float gap = (n.x() + n.y()) * (sideLine(f, w.side) - face);  // from the wall face into the room
      return hi > w.lo && lo < w.hi && gap < 0.3f && r.floor_z + it.top() > w.z0 + 0.05f && r.floor_z + it.z0 < w.z1;
    };
    std::vector<Item>& items = room_items[std::size_t(w.room)];
    items.erase(std::remove_if(items.begin(), items.end(),
                               [&](const Item& it) {
                                 return (it.category == "painting" || it.category == "mirror") && against(it);
                               }),
                items.end());
    if (std::none_of(items.begin(), items.end(), [&](const Item& it) { return it.obstacle() && against(it); }))
      kept.push_back(w);
  }
  windows = std::move(kept);
}

LightDraw drawLight(const FloorPlan& plan, Rng& rng) {
  LightDraw d;
  d.daylight = rng.uniform(0.15f, 1.6f);  // dusk to a bright day
  d.ambient = 0.45f + 0.12f * d.daylight;
  const float warm = rng.uniform(0.0f, 1.0f);
  d.lamp = Vec3(1.0f, 0.93f - 0.08f * warm, 0.85f - 0.2f * warm);
  const float overcast = rng.uniform(0.0f, 1.0f);
  d.sky = Vec3(0.85f + 0.1f * overcast, 0.92f + 0.04f * overcast, 1.0f);
  const double p_on = d.daylight < 0.6f ? 0.9 : 0.35;
  for (std::size_t i = 0; i < plan.rooms.size(); ++i) d.lamp_on.push_back(rng.chance(p_on));
  return d;
}

render::WindowLight windowGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Window& w, int glass_m,
                                   int frame_m, int obj, float daylight, const Vec3& sky) {
  const Room& r = plan.rooms[std::size_t(w.room)];
  const Rect& I = r.interior;
  const int side = w.side;
  const bool along_x = alongX(side);
  const float fixed = sideLine(I, side);
  const Vec2 n = inwardNormal(side);
  auto pt = [&](float s) { return along_x ? Vec2(s, fixed) : Vec2(fixed, s); };
  // A 6 cm frame round the pane and a mullion down the middle of a wide one, all flush.
  const float f = 0.06f;
  wallQuad(b, pt(w.lo), pt(w.hi), w.z0, w.z0 + f, n, frame_m, obj);
  wallQuad(b, pt(w.lo), pt(w.hi), w.z1 - f, w.z1, n, frame_m, obj);
  wallQuad(b, pt(w.lo), pt(w.lo + f), w.z0 + f, w.z1 - f, n, frame_m, obj);
  wallQuad(b, pt(w.hi - f), pt(w.hi), w.z0 + f, w.z1 - f, n, frame_m, obj);
  const float mid = 0.5f * (w.lo + w.hi);
  if (w.hi - w.lo > 1.0f) {
    wallQuad(b, pt(mid - 0.5f * f), pt(mid + 0.5f * f), w.z0 + f, w.z1 - f, n, frame_m, obj);
    wallQuad(b, pt(w.lo + f), pt(mid - 0.5f * f), w.z0 + f, w.z1 - f, n, glass_m, obj);
    wallQuad(b, pt(mid + 0.5f * f), pt(w.hi - f), w.z0 + f, w.z1 - f, n, glass_m, obj);
  } else {
    wallQuad(b, pt(w.lo + f), pt(w.hi - f), w.z0 + f, w.z1 - f, n, glass_m, obj);
  }
  render::WindowLight L;
  const Vec2 p0 = pt(w.lo), p1 = pt(w.hi);
  L.origin = Vec3(p0.x(), p0.y(), w.z0);
  L.u = Vec3(p1.x() - p0.x(), p1.y() - p0.y(), 0);
  L.v = Vec3(0, 0, w.z1 - w.z0);
  L.normal = Vec3(n.x(), n.y(), 0);
  L.radiance = sky * daylight;
  return L;
}

bool hasCeilingLamp(const Room& r) { return r.ceiling && !isOutdoorRoom(r.type) && r.type != RoomType::kStairs; }

render::LampLight lampGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Room& r, int lamp_m, int obj,
                               const Vec3& color) {
  const Vec2 c = r.interior.center();
  const float top = r.floor_z + plan.roomHeight(r), s = 0.18f;
  b.box(Vec3(c.x() - s, c.y() - s, top - 0.06f), Vec3(c.x() + s, c.y() + s, top), lamp_m, obj);
  render::LampLight L;
  L.position = Vec3(c.x(), c.y(), top - 0.2f);
  L.color = color;
  L.power = 2.5f;
  L.radius = 0.12f;
  return L;
}

void bakeHouseLight(assets::Scene& scene, const render::LightRig& rig) {
  // 0.5 m: light and shadow change across a wall or a floor, at about 3x the triangles.
  assets::subdivideTriangles(scene, 0.5f, std::vector<bool>(scene.triangles.size(), true));
  render::bakeLight(scene, rig);
}

}  // namespace emnav::scenes
