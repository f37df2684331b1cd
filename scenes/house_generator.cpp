#include "scenes/house_generator.h"

#include "scenes/catalog_furniture.h"

#include "assets/core/atomic_file.h"
#include "assets/exporter.h"
#include "assets/scene_builder.h"
#include "assets/semantics.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "scenes/house_lighting.h"
#include "scenes/layouts.h"
#include "scenes/plan_image.h"
#include "scenes/wall_quad.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace emnav::scenes {

using assets::Vec3;
namespace fs = std::filesystem;

std::uint64_t houseSeed(std::uint64_t seed, int index) {
  return Rng::mix(Rng::mix(seed) ^ (0xD1B54A32D192ED03ull * std::uint64_t(index + 1)));
}

std::uint64_t houseSeed(std::uint64_t seed, const std::string& split, int index) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the split's name
  for (unsigned char c : split) h = (h ^ c) * 1099511628211ull;
  return houseSeed(Rng::mix(seed ^ h), index);
}

namespace {

// A horizontal rectangle at height z facing up or down.
void flatQuad(assets::SceneBuilder& b, const Rect& r, float z, bool up, int m, int obj, float uv) {
  const Vec3 a(r.x0, r.y0, z), bb(r.x1, r.y0, z), c(r.x1, r.y1, z), d(r.x0, r.y1, z);
  if (up)
    b.quad(a, bb, c, d, m, obj, uv);
  else
    b.quad(a, d, c, bb, m, obj, uv);
}

struct SideDoor {
  float lo, hi, z0, z1;  // span along the wall, bottom and top of the gap
};

// Do two of the (sorted) gaps share a stretch of wall?
bool overlapping(const std::vector<SideDoor>& gaps) {
  for (std::size_t k = 1; k < gaps.size(); ++k)
    if (gaps[k].lo < gaps[k - 1].hi - 1e-5f) return true;
  return false;
}

// What a room's wall faces are drawn with: material m (uv_metres > 0: textured, wall_quad.h),
// and below low_top above the floor, when low_m >= 0, material low_m (wall tiles).
struct WallSkin {
  int m = -1;
  float uv_metres = 0;
  int low_m = -1;
  float low_top = 0, low_uv_metres = 0;
};

// The four wall faces of a room with their door gaps (wall below and above each gap: a
// stairwell's walls run through both storeys and have a gap on each).
// `spans`, when given, keeps per side (0 south, 1 east, 2 north, 3 west) only the wall within
// its intervals (an outdoor room's walls are the house's, where it touches a room).
// `windows` (house_lighting.h), of this room, are gaps too, with their panes drawn apart.
void roomWalls(assets::SceneBuilder& b, const FloorPlan& plan, const Room& room, const WallSkin& skin, int obj,
               const std::array<std::vector<std::pair<float, float>>, 4>* spans = nullptr,
               const std::vector<Window>& windows = {}) {
  const Rect& I = room.interior;
  const float z = room.floor_z, top = z + plan.roomHeight(room);
  for (int side = 0; side < 4; ++side) {
    std::vector<SideDoor> gaps;
    for (int di : doorsOnSide(plan, room, side)) {
      const Door& d = plan.doors[std::size_t(di)];
      const float dz = float(d.level) * plan.storeyHeight();
      gaps.push_back({d.lo, d.hi, dz, dz + d.height});
    }
    for (const Window& w : windows)
      if (w.room == room.index && w.side == side) gaps.push_back({w.lo, w.hi, w.z0, w.z1});
    std::sort(gaps.begin(), gaps.end(), [](const SideDoor& a, const SideDoor& c) { return a.lo < c.lo; });
    const bool along_x = alongX(side);
    const float fixed = sideLine(I, side);
    const Vec2 n = inwardNormal(side);
    auto pt = [&](float s) { return along_x ? Vec2(s, fixed) : Vec2(fixed, s); };
    const float split = skin.low_m >= 0 ? z + skin.low_top : z;
    auto face = [&](float s0, float s1, float z0, float z1) {
      if (z0 < split) wallQuad(b, pt(s0), pt(s1), z0, std::min(z1, split), n, skin.low_m, obj, skin.low_uv_metres, z);
      if (z1 > split) wallQuad(b, pt(s0), pt(s1), std::max(z0, split), z1, n, skin.m, obj, skin.uv_metres, z);
    };
    auto wall = [&](float s0, float s1, float z0, float z1) {
      if (!spans) return face(s0, s1, z0, z1);
      for (const auto& [lo, hi] : (*spans)[std::size_t(side)])
        if (std::min(s1, hi) > std::max(s0, lo)) face(std::max(s0, lo), std::min(s1, hi), z0, z1);
    };
    float a = along_x ? I.x0 : I.y0;
    const float end = along_x ? I.x1 : I.y1;
    if (!overlapping(gaps)) {
      for (const auto& g : gaps) {
        wall(a, g.lo, z, top);
        wall(g.lo, g.hi, z, g.z0);
        wall(g.lo, g.hi, g.z1, top);
        a = g.hi;
      }
      wall(a, end, z, top);
      continue;
    }
    // Gaps over one another (a stairwell's openings at its foot and where it arrives): the wall
    // between breakpoints, minus every gap over that stretch.
    std::vector<float> at = {a, end};
    for (const auto& g : gaps) at.insert(at.end(), {g.lo, g.hi});
    std::sort(at.begin(), at.end());
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
      const float s0 = std::max(a, at[k]), s1 = std::min(end, at[k + 1]);
      if (s1 - s0 < 1e-5f) continue;
      std::vector<std::pair<float, float>> holes;
      for (const auto& g : gaps)
        if (g.lo <= s0 + 1e-5f && g.hi >= s1 - 1e-5f) holes.push_back({g.z0, g.z1});
      std::sort(holes.begin(), holes.end());
      float zb = z;
      for (const auto& [h0, h1] : holes) {
        if (h0 > zb) wall(s0, s1, zb, std::min(h0, top));
        zb = std::max(zb, h1);
      }
      if (zb < top) wall(s0, s1, zb, top);
    }
  }
}

// Per side of room r (0 south, 1 east, 2 north, 3 west): the intervals along it that other
// rooms of its level touch.
std::array<std::vector<std::pair<float, float>>, 4> touchedSides(const FloorPlan& plan, const Room& r) {
  std::vector<Rect> others;
  for (const Room& o : plan.rooms)
    if (o.index != r.index && o.level == r.level) others.push_back(o.cell);
  std::array<std::vector<std::pair<float, float>>, 4> out;
  for (int side = 0; side < 4; ++side) out[std::size_t(side)] = touchedStretches(r.cell, side, others);
  return out;
}

// A terrace's or balcony's edges: the house's wall faces where it touches rooms (their doors
// through them), a railing 1 m high elsewhere, inside its edge.
void outdoorEdges(assets::SceneBuilder& b, const FloorPlan& plan, const Room& room, int wall_m, int wall_obj,
                  int rail_m, int rail_obj) {
  const auto touched = touchedSides(plan, room);
  roomWalls(b, plan, room, WallSkin{wall_m}, wall_obj, &touched);
  const Rect& c = room.cell;
  const float z = room.floor_z, th = 0.05f;
  for (int side = 0; side < 4; ++side)
    for (const auto& [a0, a1] : untouchedStretches(c, side, touched[std::size_t(side)])) {
      if (side == 0) b.box(Vec3(a0, c.y0, z), Vec3(a1, c.y0 + th, z + 1.0f), rail_m, rail_obj);
      if (side == 2) b.box(Vec3(a0, c.y1 - th, z), Vec3(a1, c.y1, z + 1.0f), rail_m, rail_obj);
      if (side == 1) b.box(Vec3(c.x1 - th, a0, z), Vec3(c.x1, a1, z + 1.0f), rail_m, rail_obj);
      if (side == 3) b.box(Vec3(c.x0, a0, z), Vec3(c.x0 + th, a1, z + 1.0f), rail_m, rail_obj);
    }
}

// The stair as solid steps (one box per tread, from the floor up), the threshold of the
// top door over the wall band, and a handrail on the wall at 0.9 m above the nosings.
void stairGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Stair& st, int step_m, int rail_m, int obj) {
  for (int k = 1; k < st.risers; ++k) {
    const float xa = st.first_riser + float(st.dir) * float(k - 1) * st.tread, xb = xa + float(st.dir) * st.tread;
    b.box(Vec3(std::min(xa, xb), st.y0, st.z0), Vec3(std::max(xa, xb), st.y1, st.z0 + float(k) * st.riser), step_m,
          obj);
  }
  // The top hallway's floor reaches the wall's centre line; the threshold covers the rest.
  const Door& top = plan.doors[std::size_t(st.top_door)];
  Rect sill = top.opening(plan.wall_thickness);
  (st.dir > 0 ? sill.x1 : sill.x0) = top.line;
  flatQuad(b, sill, st.z1, true, step_m, obj, 1.0f);
  // The handrail: a 5 x 5 cm bar on the wall at 0.9 m above the nosings, following the pitch.
  const float x0 = st.first_riser, x1 = st.first_riser + float(st.dir) * float(st.risers - 1) * st.tread;
  const float za = st.z0 + 0.9f, zb = za + (st.z1 - st.riser - st.z0), h = 0.05f;
  const float yi = st.y1 - 0.06f, yo = st.y1 - 0.01f;
  auto face = [&](Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3, const Vec3& n) {
    if ((p1 - p0).cross(p2 - p0).dot(n) < 0) std::swap(p1, p3);
    b.quad(p0, p1, p2, p3, rail_m, obj);
  };
  face({x0, yi, za}, {x1, yi, zb}, {x1, yi, zb + h}, {x0, yi, za + h}, {0, -1, 0});
  face({x0, yi, za + h}, {x1, yi, zb + h}, {x1, yo, zb + h}, {x0, yo, za + h}, {0, 0, 1});
  face({x0, yi, za}, {x1, yi, zb}, {x1, yo, zb}, {x0, yo, za}, {0, 0, -1});
  face({x0, yi, za}, {x0, yo, za}, {x0, yo, za + h}, {x0, yi, za + h}, {-float(st.dir), 0, 0});
  face({x1, yi, zb}, {x1, yo, zb}, {x1, yo, zb + h}, {x1, yi, zb + h}, {float(st.dir), 0, 0});
}

// A convex polygon (counter-clockwise) as a solid between heights z0 and z1.
void prism(assets::SceneBuilder& b, const std::vector<Vec2>& poly, float z0, float z1, int m, int obj) {
  auto at = [&](std::size_t i, float z) { return Vec3(poly[i].x(), poly[i].y(), z); };
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    b.triangle(at(0, z1), at(i, z1), at(i + 1, z1), m, obj);
    b.triangle(at(0, z0), at(i + 1, z0), at(i, z0), m, obj);
  }
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const std::size_t j = (i + 1) % poly.size();
    b.quad(at(i, z0), at(j, z0), at(j, z1), at(i, z1), m, obj);
  }
}

// The homes generator's flights. On a stairwell's floor, solid from the floor up (no space
// under the flight, where none could stand); over the flight below (a stacked stairwell), each
// tread (a landing too) a slab sloping with the flight, its underside a riser and 12 cm below
// its top, leaving a storey's headroom. The floor where the flight arrives, likewise.
void flightGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Stair& st, int m, int obj) {
  const Room& well = plan.rooms[std::size_t(st.room)];
  const bool solid = well.floor;
  // A solid block as boxes at most 0.25 m wide: a closed box the body fits in would be free
  // space to the graph builder (its underside a floor, its top a ceiling).
  auto block = [&](const Rect& r, float z0, float z1) {
    const bool along_x = r.width() >= r.height();
    const float len = along_x ? r.width() : r.height();
    const int n = std::max(1, int(std::ceil(len / 0.25f - 1e-4f)));
    for (int k = 0; k < n; ++k) {
      const float a = float(k) / float(n), c = float(k + 1) / float(n);
      const Rect q = along_x ? Rect{r.x0 + a * r.width(), r.y0, r.x0 + c * r.width(), r.y1}
                             : Rect{r.x0, r.y0 + a * r.height(), r.x1, r.y0 + c * r.height()};
      b.box(Vec3(q.x0, q.y0, z0), Vec3(q.x1, q.y1, z1), m, obj);
    }
  };
  for (const auto& t : st.treads) {
    const float slab = std::max(st.z0, t.top - st.riser - 0.12f);
    if (!t.poly.empty())  // a spiral's wedges: open underneath, on a post
      prism(b, t.poly, slab, t.top, m, obj);
    else if (solid)
      block(t.r, st.z0, t.top);
    else
      b.box(Vec3(t.r.x0, t.r.y0, slab), Vec3(t.r.x1, t.r.y1, t.top), m, obj);
  }
  if (st.shape == "spiral") {
    const Vec2 c = plan.rooms[std::size_t(st.room)].interior.center();
    b.cylinder(Vec3(c.x(), c.y(), st.z0), 0.1f, st.z1 - st.z0, m, obj);
  }
  if (!st.arrival_poly.empty()) prism(b, st.arrival_poly, st.z1 - 0.12f, st.z1, m, obj);
  if (st.arrival.area() <= 0) return;
  // Under the arrival: solid where the well is a flight wide (a pocket no one reaches), else
  // the well's floor goes on under it.
  const float beside = well.interior.height() - st.width;
  if (solid && beside < 0.6f && st.arrival.height() > 0.3f)
    block(st.arrival, st.z0, st.z1);
  else
    flatQuad(b, st.arrival, st.z1, true, m, obj, 1.0f);
}

// Jambs and lintel underside through the wall band, and a trim around the opening on both faces.
void doorGeometry(assets::SceneBuilder& b, const FloorPlan& plan, const Door& d, float floor_z, int wall_m, int trim_m,
                  int wall_obj, int door_obj) {
  const float t = plan.wall_thickness, h = d.height, z = floor_z;
  const Rect o = d.opening(t);
  if (d.vertical) {
    wallQuad(b, {o.x0, d.lo}, {o.x1, d.lo}, z, z + h, {0, 1}, wall_m, wall_obj);
    wallQuad(b, {o.x0, d.hi}, {o.x1, d.hi}, z, z + h, {0, -1}, wall_m, wall_obj);
  } else {
    wallQuad(b, {d.lo, o.y0}, {d.lo, o.y1}, z, z + h, {1, 0}, wall_m, wall_obj);
    wallQuad(b, {d.hi, o.y0}, {d.hi, o.y1}, z, z + h, {-1, 0}, wall_m, wall_obj);
  }
  if (d.open) return;  // wall to wall and floor to ceiling: no lintel, no frame
  flatQuad(b, o, z + h, false, wall_m, wall_obj, 1.0f);
  const float tw = 0.07f, tp = 0.015f;
  for (int s : {-1, 1}) {
    const float face = d.line + s * 0.5f * t;
    const float f0 = s < 0 ? face - tp : face, f1 = s < 0 ? face : face + tp;
    auto box = [&](float a0, float a1, float z0, float z1) {
      if (d.vertical)
        b.box(Vec3(f0, a0, z + z0), Vec3(f1, a1, z + z1), trim_m, door_obj);
      else
        b.box(Vec3(a0, f0, z + z0), Vec3(a1, f1, z + z1), trim_m, door_obj);
    };
    box(d.lo - tw, d.lo, 0, h + tw);
    box(d.hi, d.hi + tw, 0, h + tw);
    box(d.lo, d.hi, h, h + tw);
  }
}

// Where a flight arrives through an opening wider than its arrival (the U's and the spiral's,
// open along the well's whole corridor side), the rest of that opening is a drop into the well;
// a balustrade 1 m high guards it on the slab's edge, as stairwells and galleries have. Not
// where another flight rises from that storey in the same well: its foot is there.
std::vector<std::pair<float, float>> balustradeSpans(const FloorPlan& plan, const Stair& st) {
  if (st.top_door < 0 || !plan.rooms[std::size_t(st.room)].ceiling) return {};
  const Door& d = plan.doors[std::size_t(st.top_door)];
  auto along = [&](const Vec2& p) { return d.vertical ? p.y() : p.x(); };
  auto across = [&](const Vec2& p) { return d.vertical ? p.x() : p.y(); };
  float a0 = d.hi, a1 = d.lo;  // the arrival's extent along the opening
  if (!st.arrival_poly.empty()) {
    for (const Vec2& p : st.arrival_poly)
      if (std::abs(across(p) - d.line) < 1e-3f) a0 = std::min(a0, along(p)), a1 = std::max(a1, along(p));
  } else if (st.arrival.area() > 0) {
    a0 = d.vertical ? st.arrival.y0 : st.arrival.x0;
    a1 = d.vertical ? st.arrival.y1 : st.arrival.x1;
  }
  if (a1 <= a0) return {};  // no arrival on this line: the opening is the arrival
  std::vector<std::pair<float, float>> spans;
  if (a0 - d.lo > 0.05f) spans.push_back({d.lo, a0});
  if (d.hi - a1 > 0.05f) spans.push_back({a1, d.hi});
  return spans;
}

// The balustrades over `spans` of the stair's top opening: 5 cm thick on its line, 1 m high.
void balustrades(assets::SceneBuilder& b, const FloorPlan& plan, const Stair& st,
                 const std::vector<std::pair<float, float>>& spans, int m, int obj) {
  const Door& d = plan.doors[std::size_t(st.top_door)];
  const float th = 0.025f;
  for (const auto& [s0, s1] : spans) {
    if (d.vertical)
      b.box(Vec3(d.line - th, s0, st.z1), Vec3(d.line + th, s1, st.z1 + 1.0f), m, obj);
    else
      b.box(Vec3(s0, d.line - th, st.z1), Vec3(s1, d.line + th, st.z1 + 1.0f), m, obj);
  }
}

// A room's walls: its paint (or paper), material wall_m; tiles below the style's tile height in
// a tiled room.
WallSkin wallSkin(const HouseStyle& style, const Room& room, int wall_m, MaterialCache& mats) {
  const Paint& wp = style.room_walls[std::size_t(room.index)];
  WallSkin skin{wall_m, wp.texture >= 0 ? wp.uv_metres : 0.0f};
  const auto& f = style.room_finishes;
  if (std::size_t(room.index) < f.size() && f[std::size_t(room.index)] == WallFinish::kTiles) {
    skin.low_m = mats.get(style.wall_tiles);
    skin.low_top = style.tile_height;
    skin.low_uv_metres = style.wall_tiles.uv_metres;
  }
  return skin;
}

std::string objName(const std::string& category, std::map<std::string, int>& counts) {
  std::string base = category;
  std::replace(base.begin(), base.end(), ' ', '_');
  return base + "_" + std::to_string(counts[category]++);
}

// Free cell nearest the room centre that the door reaches, and the heading with the longest
// clear line of sight at eye height.
RoomView chooseView(const FloorPlan& plan, const Room& room, const std::vector<Item>& items) {
  std::vector<Rect> obs, tall;
  for (const Item& it : items) {
    if (it.room != room.index) continue;
    if (it.obstacle()) obs.push_back(it.footprint);
    if (it.top() > kCameraHeight && it.z0 < kCameraHeight) tall.push_back(it.footprint);
  }
  const RoomGrid g = roomGrid(room.interior, obs, kPlacementRadius);
  std::vector<std::uint8_t> reach;
  if (!room.doors.empty()) reach = floodFrom(g, doorSeed(plan, plan.doors[std::size_t(room.doors[0])], room.index));
  const Vec2 c = room.interior.center();
  Vec2 best = c;
  float bd = 1e30f;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = std::size_t(j) * g.nx + i;
      if (!g.free[k] || (!reach.empty() && !reach[k])) continue;
      const float dd = (g.center(i, j) - c).squaredNorm();
      if (dd < bd - 1e-9f) bd = dd, best = g.center(i, j);
    }
  float best_len = -1, heading = 0;
  const Rect lim = room.interior.shrunk(0.02f);
  for (int k = 0; k < 12; ++k) {
    const float hd = float(k) * float(M_PI) / 6.0f;
    const Vec2 dir(std::sin(hd), std::cos(hd));
    float s = 0;
    while (s < 30.0f) {
      const Vec2 p = best + dir * (s + 0.05f);
      if (!lim.contains(p)) break;
      bool hit = false;
      for (const Rect& r : tall) hit = hit || r.contains(p);
      if (hit) break;
      s += 0.05f;
    }
    if (s > best_len + 1e-4f) best_len = s, heading = hd;
  }
  return RoomView{Vec3(best.x(), best.y(), room.floor_z + kCameraHeight), heading};
}

// MatterSim heading (clockwise from +y) of the direction a piece faces.
float facingHeading(int quarter) {
  static const float h[4] = {0.0f, 1.5f * float(M_PI), float(M_PI), 0.5f * float(M_PI)};
  return h[quarter & 3];
}

bool hasEssentials(const Room& room, const std::vector<Item>& items) {
  auto has = [&](const char* cat) {
    return std::any_of(items.begin(), items.end(), [&](const Item& i) { return i.category == cat; });
  };
  switch (room.type) {
    case RoomType::kLivingRoom: return has("sofa");
    case RoomType::kKitchen: return has("fridge") && has("stove") && has("sink");
    case RoomType::kBedroom: return has("bed");
    case RoomType::kBathroom:
    case RoomType::kToilet: return has("toilet");
    default: return true;
  }
}

// An object's colour name is the paint that covers most of its pixels when the room is
// looked at from its view point (8 headings, level and 17 degrees down, 64x48), so that
// "the green sofa" is the sofa that looks green; objects no view sees keep the name of
// the paint with the largest surface. Materials are named "<colour>_<rgb>_t<texture>".
void nameRenderedColours(House& h) {
  auto scene = std::make_shared<const assets::Scene>(h.scene);
  auto r = render::makeRenderer(scene, {"embree", 1});
  const render::Intrinsics k{64, 48, float(M_PI) / 3.0f};
  render::RenderOptions ro;
  ro.outputs = render::kSemantic;
  std::vector<std::map<std::string, int>> pixels(scene->objects.size());
  for (const RoomView& v : h.views)
    for (int i = 0; i < 8; ++i)
      for (float el : {0.0f, -0.3f}) {
        render::Frame f;
        r->render({v.position, float(i) * float(M_PI) / 4.0f, el}, k, ro, f);
        for (std::size_t p = 0; p < f.triangle.data.size(); ++p) {
          const int tri = f.triangle.data[p] - 1, obj = f.object.data[p];
          if (tri < 0 || obj <= 0) continue;
          const std::string& m = scene->materials[std::size_t(scene->triangle_material[std::size_t(tri)])].name;
          ++pixels[std::size_t(obj - 1)][m.substr(0, m.find('_'))];
        }
      }
  for (int id : h.furniture_object) {
    const auto& counts = pixels[std::size_t(id - 1)];
    int best = 19;  // fewer pixels than this: keep the surface-area name
    for (const auto& [name, n] : counts)
      if (n > best) best = n, h.object_color[std::size_t(id - 1)] = name;
  }
}

}  // namespace

House generateHouse(const HouseParams& params) {
  House h;
  h.params = params;
  Rng rng(Rng::mix(params.seed));
  Rng plan_rng = rng.fork(1), style_rng = rng.fork(2), furn_rng = rng.fork(3);
  h.style = makeHouseStyle(style_rng);
  Rng wall_rng(Rng::mix(Rng::mix(params.seed) ^ 0x77A115ull));  // not from `rng`: every other draw stays
  paintWalls(h.style, params.walls, wall_rng);
  // A plan whose doors leave no wall for a room's defining piece (a bed, a stove) is drawn
  // again; after 20 tries the last one is kept.
  std::vector<std::vector<Item>> room_items;
  for (int attempt = 0; attempt < 20; ++attempt) {
    Rng pr = plan_rng.fork(std::uint64_t(attempt));
    h.plan = generateFloorPlan(params.plan, pr);
    room_items.clear();
    bool complete = true;
    for (const Room& room : h.plan.rooms) {
      Rng rr = furn_rng.fork(std::uint64_t(attempt) * 1000 + std::uint64_t(room.index));
      room_items.push_back(furnishRoom(h.plan, room.index, h.style, rr));
      complete = complete && hasEssentials(room, room_items.back());
    }
    if (complete) break;
  }
  assignRoomPaints(h.style, h.plan, style_rng);
  assignWallFinishes(h.style, h.plan, wall_rng);
  const FloorPlan& plan = h.plan;

  assets::SceneBuilder b;
  MaterialCache mats(b, h.style);
  std::vector<int> object_region;  // per object, index id - 1
  auto addObject = [&](const std::string& name, const std::string& cat, int region, const std::string& color) {
    const int id = b.addObject(name, cat);
    object_region.push_back(region);
    h.object_color.push_back(color);
    return id;
  };
  for (const Room& room : plan.rooms) {
    assets::Region reg;
    reg.label = room.label;
    reg.name = room.name;
    reg.level = room.level;
    reg.floor_z = room.floor_z;
    reg.height = plan.roomHeight(room);
    const Rect& c = room.cell;
    reg.polygon = {{c.x0, c.y0}, {c.x1, c.y0}, {c.x1, c.y1}, {c.x0, c.y1}};  // counter-clockwise
    b.addRegion(reg);
  }
  const int trim_m = mats.get(Paint{"white", Vec3::Constant(0.95f), -1, 1.0f});
  const bool lit = params.light == "homes";
  std::vector<Window>& windows = h.windows;
  if (lit) {
    windows = planWindows(plan);
    clearWindows(plan, windows, room_items);
  }
  std::vector<int> wall_obj(plan.rooms.size()), wall_mat(plan.rooms.size());
  for (const Room& room : plan.rooms) {
    const std::size_t r = std::size_t(room.index);
    const Paint& fp = h.style.floorPaint(h.style.room_floors[r]);
    const int fo = addObject("floor_" + room.name, "floor", room.index, fp.name);
    if (room.floor) flatQuad(b, room.cell, room.floor_z, true, mats.get(fp), fo, fp.uv_metres);
    const bool outdoor = isOutdoorRoom(room.type);
    if (!outdoor && room.ceiling) {
      const int co = addObject("ceiling_" + room.name, "ceiling", room.index, h.style.ceiling.name);
      flatQuad(b, room.cell, room.floor_z + plan.roomHeight(room), false, mats.get(h.style.ceiling), co, 1.0f);
    }
    const Paint& wp = h.style.room_walls[r];
    wall_mat[r] = mats.get(wp);
    wall_obj[r] = addObject("wall_" + room.name, "wall", room.index, wp.name);
    if (outdoor)
      outdoorEdges(b, plan, room, wall_mat[r], wall_obj[r], trim_m,
                   addObject("railing_" + room.name, "railing", room.index, "white"));
    else
      roomWalls(b, plan, room, wallSkin(h.style, room, wall_mat[r], mats), wall_obj[r], nullptr, windows);
  }
  for (std::size_t i = 0; i < plan.doors.size(); ++i) {
    const Door& d = plan.doors[i];
    const int a = d.room_a;
    const int door_obj = d.open ? -1 : addObject("door_" + std::to_string(i), "door", a, "white");
    doorGeometry(b, plan, d, float(d.level) * plan.storeyHeight(), wall_mat[std::size_t(a)], trim_m,
                 wall_obj[std::size_t(a)], door_obj);
  }
  for (const Stair& st : plan.stairs) {
    const int so =
        addObject("stairs_" + std::to_string(&st - plan.stairs.data()), "stairs", st.room, h.style.wood.name);
    if (st.treads.empty())
      stairGeometry(b, plan, st, mats.get(h.style.wood), trim_m, so);
    else
      flightGeometry(b, plan, st, mats.get(h.style.wood), so);
    const auto spans = balustradeSpans(plan, st);
    if (!spans.empty())
      balustrades(b, plan, st, spans, trim_m,
                  addObject("railing_" + plan.rooms[std::size_t(st.room)].name, "railing", st.top_room, "white"));
  }
  std::map<std::string, int> counts;
  std::optional<HouseModelChooser> chooser;
  if (params.catalog) chooser.emplace(*params.catalog, rng.fork(4));
  std::size_t model_triangles = 0;
  for (const Room& room : plan.rooms) {
    for (Item it : room_items[std::size_t(room.index)]) {
      it.z0 += room.floor_z;
      const int id = addObject(objName(it.category, counts), it.category, room.index, "");
      const int model = chooser && model_triangles < kHouseModelTrianglesMax ? chooser->choose(it) : -1;
      if (model >= 0) {
        const CatalogFurniture::Mesh m = params.catalog->mesh(model);
        b.appendInstance(*m.scene, params.catalog->placement(model, *m.scene, it), id);
        h.object_color[std::size_t(id - 1)] = m.color;
        model_triangles += m.scene->triangles.size();
      } else {
        h.object_color[std::size_t(id - 1)] = buildItem(it, b, id, mats);
      }
      h.furniture.push_back(it);
      h.furniture_object.push_back(id);
      h.furniture_model.push_back(model);
    }
  }
  render::LightRig rig;
  if (lit) {
    const LightMaterials lm{b.addMaterial("white_glass", Vec3(0.92f, 0.96f, 1.0f)), trim_m,
                            b.addMaterial("white_lamp_on", Vec3::Constant(0.97f)),
                            b.addMaterial("white_lamp_off", Vec3::Constant(0.9f))};
    Rng light_rng(Rng::mix(Rng::mix(params.seed) ^ 0x11647ull));  // not from `rng`: every other draw stays
    rig = buildLights(b, plan, windows, lm, light_rng, [&](const std::string& name, const std::string& cat, int room) {
      return addObject(name, cat, room, "white");
    });
  }
  h.scene = b.build();
  h.scene.source = "house_" + std::to_string(params.seed);
  // Regions are known exactly: every object belongs to the room it was built for.
  for (std::size_t i = 0; i < h.scene.objects.size(); ++i) h.scene.objects[i].region = object_region[i];
  for (std::size_t t = 0; t < h.scene.triangles.size(); ++t) {
    const int o = h.scene.triangle_object[t];
    h.scene.triangle_region[t] = o > 0 ? object_region[std::size_t(o - 1)] : -1;
  }
  for (const Room& room : plan.rooms) h.views.push_back(chooseView(plan, room, h.furniture));
  // On the stairs: the middle of the foot landing, looking up the flight.
  for (const Stair& st : plan.stairs) {
    const Rect& in = plan.rooms[std::size_t(st.room)].interior;
    if (!st.treads.empty()) {  // from the corridor at the well's opening, looking in
      const float x = st.shape == "U" ? 0.5f * (in.x0 + in.x1) : st.dir > 0 ? in.x0 + 0.45f : in.x1 - 0.45f;
      h.views[std::size_t(st.room)] = RoomView{Vec3(x, st.opening.y1 + 0.4f, st.z0 + kCameraHeight), float(M_PI)};
      continue;
    }
    const float x = st.dir > 0 ? 0.5f * (in.x0 + st.first_riser) : 0.5f * (in.x1 + st.first_riser);
    h.views[std::size_t(st.room)] = RoomView{Vec3(x, 0.5f * (in.y0 + in.y1), st.z0 + kCameraHeight),
                                             st.dir > 0 ? 0.5f * float(M_PI) : 1.5f * float(M_PI)};
  }
  if (params.render_colors) nameRenderedColours(h);
  if (lit) bakeHouseLight(h.scene, rig);
  return h;
}

nlohmann::json houseSemantics(const House& h) {
  nlohmann::json j = assets::semanticsToJson(h.scene);
  for (auto& o : j["objects"]) {
    const int id = o.value("id", 0);
    if (id >= 1 && std::size_t(id) <= h.object_color.size()) o["color"] = h.object_color[std::size_t(id - 1)];
  }
  return j;
}

nlohmann::json houseInfo(const House& h) {
  using nlohmann::json;
  const FloorPlan& p = h.plan;
  json j;
  j["format"] = "emnav-house";
  j["version"] = 1;
  j["seed"] = h.params.seed;
  j["params"] = {
      {"floors", h.params.plan.floors}, {"min_rooms", h.params.plan.min_rooms}, {"max_rooms", h.params.plan.max_rooms}};
  // The generator (floor_plan.h); houses without the key are the classic generator's (its
  // house.json is as it was before there were two).
  if (p.generator != "classic") {
    j["params"]["generator"] = p.generator;
    j["shape"] = p.shape;
    // Terraces and balconies have no ceiling: the graph covers the house's rooms, outdoor ones
    // too. Corridors of 1.2 m and stairwells a flight wide: spots onto narrow passages'
    // centre lines, as for imported homes (graph_stages.h).
    j["graph_settings"] = {{"indoor", "rooms"}, {"passage_spots", true}};
  }
  j["rng"] = "mt19937_64 with emnav's own distributions (scenes/rng.h)";
  j["footprint"] = {p.footprint.x0, p.footprint.y0, p.footprint.x1, p.footprint.y1};
  j["area"] = p.footprint.area();
  j["levels"] = p.levels;
  j["wall_height"] = p.wall_height;
  j["wall_thickness"] = p.wall_thickness;
  j["door_width"] = p.door_width;
  j["door_height"] = p.door_height;
  j["layout_attempts"] = p.attempts;
  json rooms = json::array();
  for (const Room& r : p.rooms) {
    const RoomView& v = h.views[std::size_t(r.index)];
    rooms.push_back(
        {{"region", r.index},
         {"label", r.label},
         {"name", r.name},
         {"level", r.level},
         {"cell", {r.cell.x0, r.cell.y0, r.cell.x1, r.cell.y1}},
         {"interior", {r.interior.x0, r.interior.y0, r.interior.x1, r.interior.y1}},
         {"doors", r.doors},
         {"wall_color", h.style.room_walls[std::size_t(r.index)].name},
         {"floor", h.style.room_floors[std::size_t(r.index)] == FloorKind::kWood   ? "wood"
                   : h.style.room_floors[std::size_t(r.index)] == FloorKind::kTile ? "tile"
                                                                                   : "carpet"},
         {"view", {{"position", {v.position.x(), v.position.y(), v.position.z()}}, {"heading", v.heading}}}});
    const auto& finishes = h.style.room_finishes;
    if (std::size_t(r.index) < finishes.size())  // `--walls textured` only: other houses' files stay as they were
      rooms.back()["wall_finish"] = wallFinishName(finishes[std::size_t(r.index)]);
  }
  j["rooms"] = rooms;
  json doors = json::array();
  for (const Door& d : p.doors)
    doors.push_back({{"rooms", {d.room_a, d.room_b}},
                     {"level", d.level},
                     {"center", {d.center().x(), d.center().y()}},
                     {"axis", d.vertical ? "x" : "y"},
                     {"span", {d.lo, d.hi}},
                     {"height", d.height}});
  for (std::size_t i = 0; i < p.doors.size(); ++i)
    if (p.doors[i].open) doors[i]["open"] = true;
  j["doors"] = doors;
  json furn = json::array();
  for (std::size_t i = 0; i < h.furniture.size(); ++i) {
    const Item& it = h.furniture[i];
    const int id = h.furniture_object[i];
    furn.push_back({{"object", id},
                    {"category", it.category},
                    {"variant", it.variant},
                    {"room", it.room},
                    {"color", h.object_color[std::size_t(id - 1)]},
                    {"footprint", {it.footprint.x0, it.footprint.y0, it.footprint.x1, it.footprint.y1}},
                    {"z", {it.z0, it.top()}},
                    {"facing", facingHeading(it.quarter)}});
    if (h.params.catalog && h.furniture_model[i] >= 0) {
      const auto& m = h.params.catalog->catalog().models[std::size_t(h.furniture_model[i])];
      furn.back()["model"] = {{"id", m.id}, {"name", m.name}, {"creator", m.creator}, {"library", m.library}};
    }
  }
  j["furniture"] = furn;
  if (h.params.walls != "saturated") j["params"]["walls"] = h.params.walls;
  if (h.params.light != "flat") {
    j["params"]["light"] = h.params.light;
    nlohmann::json ws = nlohmann::json::array();  // room, side (0 S, 1 E, 2 N, 3 W), span along it, sill, head
    for (const Window& w : h.windows) ws.push_back({w.room, w.side, w.lo, w.hi, w.z0, w.z1});
    j["windows"] = std::move(ws);
  }
  // Which catalogs furnished the house, by version and hash (the same house on every machine
  // has the same ones), with their licences: the CC-BY models' creators are in "furniture".
  if (h.params.catalog) {
    json libs = json::array();
    for (const auto& lib : h.params.catalog->catalog().libraries)
      libs.push_back({{"name", lib.name},
                      {"file", lib.path.filename().string()},
                      {"version", lib.version},
                      {"hash", lib.hash},
                      {"license", lib.license}});
    j["params"]["furniture"] = "catalog";
    j["furniture_catalog"] = libs;
    j["graph_settings"]["furniture_boxes"] = true;  // the models' boxes collide, not their triangles
  }
  j["style"] = {{"wall", h.style.wall_base.name},
                {"wood", h.style.wood.name},
                {"fabrics", {h.style.fabrics[0].name, h.style.fabrics[1].name, h.style.fabrics[2].name}},
                {"appliance", h.style.appliance.name}};
  if (p.levels > 1) {
    j["storey_height"] = p.storeyHeight();
    j["slab_thickness"] = p.slab_thickness;
    json stairs = json::array();
    for (const Stair& st : p.stairs) {
      if (!st.treads.empty()) {  // the homes generator's: its shape and treads
        json treads = json::array();
        for (const auto& t : st.treads) {
          treads.push_back({t.r.x0, t.r.y0, t.r.x1, t.r.y1, t.top});
          if (!t.poly.empty()) {  // a spiral's wedge: its bounds, its top, then its corners
            json corners = json::array();
            for (const auto& q : t.poly) corners.push_back({q.x(), q.y()});
            treads.back().push_back(corners);
          }
        }
        stairs.push_back({{"shape", st.shape},
                          {"room", st.room},
                          {"foot_room", st.foot_room},
                          {"top_room", st.top_room},
                          {"doors", {st.foot_door, st.top_door}},
                          {"risers", st.risers},
                          {"riser", st.riser},
                          {"tread", st.tread},
                          {"width", st.width},
                          {"z", {st.z0, st.z1}},
                          {"treads", treads}});
        continue;
      }
      const Rect run = st.run();
      stairs.push_back({{"room", st.room},
                        {"foot_room", st.foot_room},
                        {"top_room", st.top_room},
                        {"doors", {st.foot_door, st.top_door}},
                        {"direction", st.dir > 0 ? "+x" : "-x"},
                        {"risers", st.risers},
                        {"riser", st.riser},
                        {"tread", st.tread},
                        {"width", st.width},
                        {"z", {st.z0, st.z1}},
                        {"run", {run.x0, run.y0, run.x1, run.y1}},
                        {"opening", {st.opening.x0, st.opening.y0, st.opening.x1, st.opening.y1}}});
    }
    j["stairs"] = stairs;
  }
  j["triangles"] = h.scene.triangleCount();
  return j;
}

void writeHouse(const House& h, const fs::path& dir, bool mesh) {
  AtomicPath out(dir);
  fs::create_directories(out.tmp());
  if (mesh) {
    assets::saveScene(h.scene, out.tmp() / "house.glb", /*with_sidecar=*/false);
    writeJsonAtomic(assets::sidecarPath(out.tmp() / "house.glb"), houseSemantics(h));
  }
  render::writePngRGB(out.tmp() / "plan.png", drawPlan(h));
  writeJsonAtomic(out.tmp() / "house.json", houseInfo(h));
  out.commit();
}

}  // namespace emnav::scenes
