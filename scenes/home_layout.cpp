#include "scenes/home_layout.h"

#include "assets/core/error.h"
#include "scenes/plan_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace emnav::scenes {
namespace {

using namespace plan_parts;

float snap(float v) { return roundTo(v, 0.05f); }

// What every storey of a house shares: its corridors (the same cells on every storey, so that
// the stair arrives in one), the areas rooms fill, and the stair's cell beside a corridor.
struct Frame {
  struct Storey {
    std::vector<Rect> corridors;
    std::vector<std::pair<int, int>> turns;  // open links between corridors
    std::vector<Rect> day, night;            // areas for the day and the night rooms
    // The ground floor of a rectangle: the corridor starts with an opening from the day room
    // at this wall, which must be a room people walk through.
    bool hub_at_start = false;
    Adjacency start{};
  };
  Storey ground, upper;
  Rect stair;  // the stairwell cell (area 0: one storey); its north side opens onto `stair_corridor`
  int stair_corridor = 0;
};

// The stair that fits a storey: its shape and its cell's size, along the corridor (x) and away
// from it (y).
struct StairFit {
  std::string shape;
  int risers = 0;
  float riser = 0, width = 0, sx = 0, sy = 0;
  // Straight: climbs towards +x; U: up on the west side. The same for every flight, so that
  // stacked flights keep a storey's headroom over one another.
  bool east = true;
};

StairFit fitStair(const std::string& shape, float storey, float t, Rng& rng) {
  StairFit f;
  f.shape = shape;
  f.risers = int(std::ceil(storey / kMaxRiser - 1e-4f));
  f.riser = storey / float(f.risers);
  f.width = snap(rng.uniform(0.9f, 1.05f));
  f.east = rng.chance(0.5);
  if (shape == "straight") {
    f.sx = snap(2 * 0.9f + float(f.risers - 1) * kTread + t + 0.05f);  // landings at both ends
    f.sy = snap(f.width + t + 0.05f);
  } else if (shape == "spiral") {  // wedges round a post in a square well, the width its radius
    f.width = snap(rng.uniform(1.0f, 1.1f));
    f.sx = f.sy = snap(2 * f.width + t + 0.05f);
  } else if (shape == "L" || shape == "winder") {
    // Away from the corridor, a quarter landing (or three winders) at the far corner, across
    // the far side, and a walkway back to the corridor above the floor beside the flights.
    const int up = (f.risers + 1) / 2;
    const int first = shape == "L" ? up - 1 : up - 2, second = f.risers - 1 - first - (shape == "L" ? 1 : 3);
    f.sy = snap(float(first) * kTread + f.width + t + 0.05f);
    f.sx = snap(f.width + float(second) * kTread + 0.9f + t + 0.05f);
  } else {  // U: up and back beside each other, a half landing at the far end
    const int up = (f.risers + 1) / 2;
    f.sx = snap(2 * f.width + 0.1f + t + 0.05f);
    f.sy = snap(float(up - 1) * kTread + f.width + t + 0.05f);
  }
  return f;
}

// The polygon counter-clockwise.
std::vector<Vec2> counterClockwise(std::vector<Vec2> poly) {
  float area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &p = poly[i], &q = poly[(i + 1) % poly.size()];
    area2 += p.x() * q.y() - q.x() * p.y();
  }
  if (area2 < 0) std::reverse(poly.begin(), poly.end());
  return poly;
}

// A spiral's wedge from angle a to b (radians clockwise from north) between radii r0 and r1
// round c, counter-clockwise.
std::vector<Vec2> wedge(const Vec2& c, float r0, float r1, float a, float b) {
  auto at = [&](float r, float phi) { return Vec2(c.x() + r * std::sin(phi), c.y() + r * std::cos(phi)); };
  std::vector<Vec2> out = {at(r0, b), at(r0, a)};
  const int n = std::max(2, int(std::ceil((b - a) / 0.12f)));
  for (int k = 0; k <= n; ++k) out.push_back(at(r1, a + (b - a) * float(k) / float(n)));
  return counterClockwise(std::move(out));
}

Rect boundsOf(const std::vector<Vec2>& poly) {
  Rect b{1e30f, 1e30f, -1e30f, -1e30f};
  for (const Vec2& p : poly)
    b = Rect{std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()), std::max(b.y1, p.y())};
  return b;
}

// Carves the stair cell (sx by sy, its north side on the line y = top, from x = x0) out of
// the areas it overlaps: each is cut into the parts around the cell. A part too shallow for
// a room joins the cell (a stair hall). False when the cell does not lie inside one area.
bool carveStair(std::vector<Rect>& areas, float x0, float top, const StairFit& f, Rect& cell) {
  cell = Rect{x0, top - f.sy, x0 + f.sx, top};
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const Rect a = areas[i];
    if (cell.x0 < a.x0 - 1e-3f || cell.x1 > a.x1 + 1e-3f || cell.y0 < a.y0 - 1e-3f || cell.y1 > a.y1 + 1e-3f) continue;
    if (cell.y0 - a.y0 < 2.6f) cell.y0 = a.y0;
    areas.erase(areas.begin() + long(i));
    if (cell.y0 > a.y0) areas.push_back(Rect{cell.x0, a.y0, cell.x1, cell.y0});
    if (cell.x0 - a.x0 > 1e-3f) areas.push_back(Rect{a.x0, a.y0, cell.x0, a.y1});
    if (a.x1 - cell.x1 > 1e-3f) areas.push_back(Rect{cell.x1, a.y0, a.x1, a.y1});
    for (const Rect& r : areas)
      if (std::min(r.width(), r.height()) < 1.6f) return false;
    return true;
  }
  return false;
}

// A rectangle: the day zone west, the night zone east off a corridor that starts with an
// opening from the day zone, straight or turning (an L). Upper storeys: the corridor runs on
// across the house.
bool rectangleFrame(float day_area, float night_area, float hw, const StairFit* stair, Rng& rng, Frame& f) {
  const float D = snap(rng.uniform(7.2f, 9.6f));
  const float Wd = snap(std::max(4.2f, day_area / D));
  const float Wn = snap(std::max(stair ? stair->sx + 2.8f : 5.6f, night_area / (D - hw)));
  const float yc = snap(rng.uniform(0.35f, 0.65f) * (D - hw));
  if (yc < 2.6f || D - hw - yc < 2.6f) return false;
  const float W = Wd + Wn;
  Frame::Storey g;
  g.day = {Rect{0, 0, Wd, D}};
  float end_x = W;  // where the corridor along x ends
  if (rng.chance(0.55) && Wn >= 2.6f + hw + 2.6f) {
    const float xe = snap(Wd + rng.uniform(0.4f, 0.65f) * (Wn - hw));
    if (xe - Wd < 2.6f || W - xe - hw < 2.6f) return false;
    g.corridors = {Rect{Wd, yc, xe + hw, yc + hw}, Rect{xe, yc + hw, xe + hw, D}};
    g.turns = {{0, 1}};
    g.night = {Rect{Wd, 0, W, yc}, Rect{Wd, yc + hw, xe, D}, Rect{xe + hw, yc, W, D}};
    end_x = xe + hw;
  } else {
    const float end = Wn >= 7.0f && rng.chance(0.5) ? snap(rng.uniform(2.8f, 3.4f)) : 0.0f;
    g.corridors = {Rect{Wd, yc, W - end, yc + hw}};
    g.night = {Rect{Wd, 0, W - end, yc}, Rect{Wd, yc + hw, W - end, D}};
    if (end > 0) g.night.push_back(Rect{W - end, 0, W, D});
    end_x = W - end;
  }
  g.hub_at_start = true;
  g.start = Adjacency{-1, -1, true, Wd, yc, yc + hw};
  Frame::Storey u = g;
  u.hub_at_start = false;
  u.corridors[0].x0 = 0;
  u.day.clear();
  u.night.push_back(Rect{0, 0, Wd, yc});
  u.night.push_back(Rect{0, yc + hw, Wd, D});
  if (stair) {
    if (Wd + stair->sx > end_x - 0.5f || stair->sy > yc) return false;
    Rect cell;
    if (!carveStair(g.night, Wd, yc, *stair, cell) || !carveStair(u.night, Wd, yc, *stair, cell)) return false;
    f.stair = cell;
    f.stair_corridor = 0;
  }
  f.ground = std::move(g), f.upper = std::move(u);
  return true;
}

// An L, T or U: the day zone in the main block, a corridor along its back (the spine) turning
// into each wing, night rooms on either side of the wings' corridors. The stair, if any, at one
// end of the day zone on the spine.
bool wingedFrame(float day_area, float night_area, float hw, const std::string& shape, const StairFit* stair, Rng& rng,
                 Frame& f) {
  const int wings = shape == "U" ? 2 : 1;
  const float D = snap(rng.uniform(6.4f, 8.6f));
  const float night = night_area / float(wings);
  const bool both = night > 22.0f || rng.chance(0.5);  // rooms on both sides of a wing's corridor
  const float ww = snap(both ? rng.uniform(2.7f, 3.4f) * 2 + hw : rng.uniform(3.0f, 3.8f) + hw);
  const float dw = snap(std::max(4.2f, night / (ww - hw)));
  float W = snap(std::max(day_area / (D - hw), shape == "U" ? 2 * ww + 2.6f : ww + 2.8f));
  if (stair) W = std::max(W, snap(stair->sx + 3.0f));
  if (W > 16.0f || dw > 12.0f) return false;
  Frame::Storey g;
  g.day = {Rect{0, 0, W, D - hw}};
  g.corridors = {Rect{0, D - hw, W, D}};
  std::vector<float> at;  // wings' west edges
  if (shape == "U") at = {0, W - ww};
  if (shape == "L") at = {rng.chance(0.5) ? 0.0f : W - ww};
  if (shape == "T") at = {snap(0.5f * (W - ww))};
  for (float ax : at) {
    const float end = dw >= 6.0f && rng.chance(0.6) ? snap(rng.uniform(2.8f, 3.4f)) : 0.0f;
    const float cx = both ? ax + snap(0.5f * (ww - hw)) : (rng.chance(0.5) ? ax : ax + ww - hw);
    g.corridors.push_back(Rect{cx, D, cx + hw, D + dw - end});
    g.turns.push_back({0, int(g.corridors.size()) - 1});
    if (cx - ax >= 2.5f) g.night.push_back(Rect{ax, D, cx, D + dw - end});
    if (ax + ww - cx - hw >= 2.5f) g.night.push_back(Rect{cx + hw, D, ax + ww, D + dw - end});
    if (end > 0) g.night.push_back(Rect{ax, D + dw - end, ax + ww, D + dw});
  }
  Frame::Storey u = g;
  u.night.insert(u.night.end(), u.day.begin(), u.day.end());
  u.day.clear();
  if (stair) {
    const float x0 = rng.chance(0.5) ? 0.0f : W - stair->sx;
    Rect cell;
    if (!carveStair(g.day, x0, D - hw, *stair, cell) || !carveStair(u.night, x0, D - hw, *stair, cell)) return false;
    f.stair = cell;
    f.stair_corridor = 0;
  }
  f.ground = std::move(g), f.upper = std::move(u);
  return true;
}

// A storey being drawn: cells and their types; open links (no wall between: an open plan, a
// corridor's turn); rooms carved out of a bedroom (an en-suite, a walk-in closet), reached
// through it only; a terrace or balcony and the room it opens from.
struct Draft {
  std::vector<Rect> cells;
  std::vector<RoomType> types;
  std::vector<std::pair<int, int>> open;
  std::vector<std::pair<int, int>> behind;  // (carved room, the bedroom it opens into)
  int outdoor = -1, outdoor_room = -1;
  int add(const Rect& r, RoomType t) {
    cells.push_back(r), types.push_back(t);
    return int(cells.size()) - 1;
  }
  bool carved(int i) const {
    return std::any_of(behind.begin(), behind.end(), [&](const auto& p) { return p.first == i; });
  }
};

// The rooms of a storey: the day zone's and the night zone's.
struct Program {
  std::vector<Want> day, night;
};

Program drawProgram(int level, int floors, int n, Rng& rng) {
  Program p;
  auto want = [&](std::vector<Want>& to, RoomType t) { to.push_back({t, roomArea(t, rng)}); };
  const int bedrooms = std::clamp(int(std::lround(float(n - 3) * 0.45f)), 1, 4);
  if (level > 0) {  // upper storeys: bedrooms and bathrooms, an office, a closet
    for (int i = 0; i < std::max(2, bedrooms); ++i) want(p.night, RoomType::kBedroom);
    want(p.night, RoomType::kBathroom);
    if (rng.chance(0.4)) want(p.night, RoomType::kOffice);
    if (rng.chance(0.4)) want(p.night, RoomType::kToilet);
    if (rng.chance(0.3)) want(p.night, RoomType::kCloset);
    return p;
  }
  // The living room, dining room and kitchen first and in a row, so that the split keeps them
  // side by side (an open plan needs them adjacent).
  want(p.day, RoomType::kLivingRoom);
  if (rng.chance(0.75)) want(p.day, RoomType::kDiningRoom);
  want(p.day, RoomType::kKitchen);
  if (rng.chance(0.55)) want(p.day, RoomType::kEntryway);
  if (rng.chance(0.5)) want(p.day, RoomType::kToilet);
  if (rng.chance(0.35)) want(p.day, RoomType::kLaundryRoom);
  if (floors > 1) {  // the ground floor of a house with bedrooms upstairs
    want(p.night, rng.chance(0.5) ? RoomType::kOffice : RoomType::kBedroom);
    want(p.night, rng.chance(0.5) ? RoomType::kBathroom : RoomType::kLaundryRoom);
    if (rng.chance(0.4)) want(p.night, RoomType::kCloset);
    return p;
  }
  for (int i = 0; i < bedrooms; ++i) want(p.night, RoomType::kBedroom);
  want(p.night, RoomType::kBathroom);
  if (bedrooms >= 3 && rng.chance(0.6)) want(p.night, RoomType::kBathroom);
  if (rng.chance(0.4)) want(p.night, RoomType::kOffice);
  if (rng.chance(0.3)) want(p.night, RoomType::kCloset);
  return p;
}

float total(const std::vector<Want>& w) {
  float s = 0;
  for (const auto& x : w) s += x.area;
  return s;
}

// Splits r into one room per want; false when a room comes out too narrow or too long.
bool fill(Draft& d, const Rect& r, const std::vector<Want>& wants, Rng& rng) {
  if (wants.empty()) return true;
  std::vector<int> ids(wants.size());
  std::iota(ids.begin(), ids.end(), 0);
  std::vector<Rect> cells(wants.size());
  splitRooms(ids, wants, r, rng, cells);
  for (std::size_t i = 0; i < wants.size(); ++i) {
    const Rect& c = cells[i];
    const float mn = std::min(c.width(), c.height()), mx = std::max(c.width(), c.height());
    if (mn < minDimension(wants[i].type) || mx > 2.8f * mn) return false;
    d.add(c, wants[i].type);
  }
  return true;
}

// Deals rooms (largest first) to the areas, each to the one least filled for its size, keeping
// the given order within an area when `keep_order` (the day zone's row); then fills each area.
// An area no room went to becomes a closet when it is small, a bedroom or an office when it is
// not.
bool fillAreas(Draft& d, const std::vector<Want>& rooms, const std::vector<Rect>& areas, bool keep_order, Rng& rng) {
  std::vector<std::size_t> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rooms[a].area > rooms[b].area; });
  std::vector<std::vector<std::size_t>> to(areas.size());
  std::vector<float> got(areas.size(), 0.0f);
  for (std::size_t i : order) {
    std::size_t best = 0;
    float best_fill = 1e30f;
    for (std::size_t a = 0; a < areas.size(); ++a) {
      const float f = (got[a] + rooms[i].area) / areas[a].area();
      if (f < best_fill) best_fill = f, best = a;
    }
    to[best].push_back(i), got[best] += rooms[i].area;
  }
  for (std::size_t a = 0; a < areas.size(); ++a) {
    std::vector<Want> wants;
    if (keep_order) std::sort(to[a].begin(), to[a].end());
    for (std::size_t i : to[a]) wants.push_back(rooms[i]);
    if (wants.empty()) {
      const float area = areas[a].area();
      wants.push_back({area <= 5.0f      ? RoomType::kCloset
                       : rng.chance(0.5) ? RoomType::kOffice
                                         : RoomType::kBedroom,
                       area});
    }
    if (!keep_order) rng.shuffle(wants);
    if (!fill(d, areas[a], wants, rng)) return false;
  }
  return true;
}

// The cell sharing the wall segment with cell `from`, -1 if none.
int touching(const Draft& d, int from, const Adjacency& seg) {
  for (const auto& ad : adjacencies(d.cells, 0.5f)) {
    if (ad.vertical != seg.vertical || std::abs(ad.line - seg.line) > 1e-3f) continue;
    if (std::min(ad.hi, seg.hi) - std::max(ad.lo, seg.lo) < 0.5f) continue;
    if (ad.a == from) return ad.b;
    if (ad.b == from) return ad.a;
  }
  return -1;
}

bool isDayHub(RoomType t) {
  return t == RoomType::kLivingRoom || t == RoomType::kDiningRoom || t == RoomType::kEntryway ||
         t == RoomType::kHallway;
}

// Carves a room of `depth` off one end of bedroom b (across its long axis), when the rest stays
// a bedroom with a wall to a hub for its door; the carved room opens into the bedroom only.
bool carve(Draft& d, int b, RoomType type, float depth, float door_len, Rng& rng) {
  const Rect c = d.cells[std::size_t(b)];
  const bool along_x = c.width() >= c.height();
  const float len = along_x ? c.width() : c.height();
  if (len - depth < 2.8f) return false;
  const int first = rng.chance(0.5) ? 0 : 1;
  for (int k = 0; k < 2; ++k) {
    const bool low = (first + k) % 2 == 0;  // carve at the low end
    Rect bed = c, room = c;
    if (along_x) {
      if (low)
        room.x1 = bed.x0 = c.x0 + depth;
      else
        room.x0 = bed.x1 = c.x1 - depth;
    } else {
      if (low)
        room.y1 = bed.y0 = c.y0 + depth;
      else
        room.y0 = bed.y1 = c.y1 - depth;
    }
    Draft trial = d;
    trial.cells[std::size_t(b)] = bed;
    const int r = trial.add(room, type);
    bool reachable = false;
    for (const auto& ad : adjacencies(trial.cells, door_len)) {
      const int other = ad.a == b ? ad.b : ad.b == b ? ad.a : -1;
      if (other >= 0 && other != r && !isLeafRoom(trial.types[std::size_t(other)]) && !trial.carved(other) &&
          trial.types[std::size_t(other)] != RoomType::kStairs)
        reachable = true;
    }
    if (!reachable) continue;
    trial.behind.push_back({r, b});
    d = std::move(trial);
    return true;
  }
  return false;
}

// En-suite bathroom behind the largest bedroom, a walk-in closet behind another (or the same).
void carveSuites(Draft& d, float door_len, Rng& rng) {
  int master = -1;
  for (std::size_t i = 0; i < d.cells.size(); ++i)
    if (d.types[i] == RoomType::kBedroom && (master < 0 || d.cells[i].area() > d.cells[std::size_t(master)].area()))
      master = int(i);
  if (master < 0) return;
  const Rect m = d.cells[std::size_t(master)];
  if (m.area() >= 12.0f && std::min(m.width(), m.height()) >= 2.9f && rng.chance(0.65))
    carve(d, master, RoomType::kBathroom, snap(rng.uniform(1.8f, 2.2f)), door_len, rng);
  if (!rng.chance(0.35)) return;
  for (std::size_t i = 0; i < d.cells.size(); ++i) {
    if (d.types[i] != RoomType::kBedroom || d.cells[i].area() < 11.0f) continue;
    if (carve(d, int(i), RoomType::kCloset, snap(rng.uniform(1.6f, 1.9f)), door_len, rng)) return;
  }
}

// The open plan: the living room, dining room and kitchen as one space where each touches the
// next along 1.5 m or more; false (no open plan) when they do not all join.
bool openPlan(Draft& d) {
  std::vector<int> members;
  for (std::size_t i = 0; i < d.types.size(); ++i)
    if (d.types[i] == RoomType::kLivingRoom || d.types[i] == RoomType::kDiningRoom || d.types[i] == RoomType::kKitchen)
      members.push_back(int(i));
  if (members.size() < 2) return false;
  std::vector<std::pair<int, int>> links;
  for (const auto& ad : adjacencies(d.cells, 1.5f))
    if (ad.a < ad.b && std::count(members.begin(), members.end(), ad.a) &&
        std::count(members.begin(), members.end(), ad.b))
      links.push_back({ad.a, ad.b});
  std::vector<int> seen = {members.front()};
  for (std::size_t k = 0; k < seen.size(); ++k)
    for (const auto& [a, b] : links) {
      const int o = a == seen[k] ? b : b == seen[k] ? a : -1;
      if (o >= 0 && std::find(seen.begin(), seen.end(), o) == seen.end()) seen.push_back(o);
    }
  if (seen.size() != members.size()) return false;
  d.open.insert(d.open.end(), links.begin(), links.end());
  return true;
}

// A stretch of a cell's wall no other cell touches: side 0 south, 1 east, 2 north, 3 west.
struct Stretch {
  int side;
  float line, lo, hi;
};

std::vector<Stretch> exteriorSides(const Draft& d, int i, const std::vector<Rect>& others) {
  const Rect& c = d.cells[std::size_t(i)];
  std::vector<Rect> all = d.cells;
  all.insert(all.end(), others.begin(), others.end());
  std::vector<Stretch> out;
  for (int side = 0; side < 4; ++side) {
    const float line = sideLine(c, side);
    for (const auto& [lo, hi] : untouchedStretches(c, side, touchedStretches(c, side, all)))
      out.push_back({side, line, lo, hi});
  }
  return out;
}

// A terrace or balcony outside room r, along its longest exterior stretch of 2.8 m or more,
// clear of every cell (`others`: the house's other storeys' outdoor rooms and the stair).
void addOutdoor(Draft& d, int r, RoomType type, const std::vector<Rect>& others, Rng& rng) {
  std::vector<Stretch> sides = exteriorSides(d, r, others);
  std::stable_sort(sides.begin(), sides.end(),
                   [](const Stretch& a, const Stretch& b) { return a.hi - a.lo > b.hi - b.lo; });
  for (const auto& s : sides) {
    const float len = s.hi - s.lo;
    if (len < 2.8f) break;
    const float l = snap(std::min(len - 0.3f, rng.uniform(2.8f, 4.6f))), depth = snap(rng.uniform(1.6f, 2.4f));
    const float lo = snap(s.lo + rng.uniform(0.0f, len - l)), hi = lo + l;
    Rect t;
    if (s.side == 1 || s.side == 3)
      t = s.side == 1 ? Rect{s.line, lo, s.line + depth, hi} : Rect{s.line - depth, lo, s.line, hi};
    else
      t = s.side == 2 ? Rect{lo, s.line, hi, s.line + depth} : Rect{lo, s.line - depth, hi, s.line};
    auto clear = [&](const std::vector<Rect>& v) {
      return std::none_of(v.begin(), v.end(), [&](const Rect& c) { return c.overlaps(t); });
    };
    if (clear(d.cells) && clear(others)) {
      d.outdoor = d.add(t, type), d.outdoor_room = r;
      return;
    }
  }
}

// Adds a storey's draft to the plan at `level`: its rooms, the door tree over those not carved
// (the stair cell, a carved room and the terrace outside it), openings for the open links, and
// the fixed doors. Returns the plan index of the draft's first cell, -1 when no tree exists.
int addStorey(const Draft& d, int level, int stair_cell, FloorPlan& plan, std::vector<int>& per_type, Rng& rng) {
  const float t = plan.wall_thickness, margin = 0.5f * t + 0.3f, door_len = plan.door_width + 2.0f * margin;
  std::vector<int> index;  // tree room -> draft cell
  std::vector<Rect> cells;
  std::vector<RoomType> types;
  for (std::size_t i = 0; i < d.cells.size(); ++i)
    if (!d.carved(int(i)) && int(i) != d.outdoor && int(i) != stair_cell)
      index.push_back(int(i)), cells.push_back(d.cells[i]), types.push_back(d.types[i]);
  std::vector<int> tree_of(d.cells.size(), -1);
  for (std::size_t k = 0; k < index.size(); ++k) tree_of[std::size_t(index[k])] = int(k);
  std::vector<std::pair<int, int>> joined;
  for (const auto& [a, b] : d.open)
    if (tree_of[std::size_t(a)] >= 0 && tree_of[std::size_t(b)] >= 0)
      joined.push_back({tree_of[std::size_t(a)], tree_of[std::size_t(b)]});
  std::vector<Adjacency> chosen;
  if (!chooseDoors(cells, types, door_len, rng, chosen, joined)) return -1;
  const int base = int(plan.rooms.size());
  for (std::size_t i = 0; i < d.cells.size(); ++i) addRoom(plan, d.types[i], d.cells[i], level, per_type);
  for (Adjacency ad : chosen) {
    ad.a = base + index[std::size_t(ad.a)], ad.b = base + index[std::size_t(ad.b)];
    addDoor(plan, ad, level, margin, rng);
  }
  std::vector<std::pair<int, int>> fixed = d.behind;
  if (d.outdoor >= 0) fixed.push_back({d.outdoor, d.outdoor_room});
  const auto adj = adjacencies(d.cells, door_len);
  for (const auto& [r, into] : fixed) {
    auto it = std::find_if(adj.begin(), adj.end(), [&, r = r, into = into](const Adjacency& ad) {
      return (ad.a == r && ad.b == into) || (ad.a == into && ad.b == r);
    });
    if (it == adj.end()) return -1;
    Adjacency ad = *it;
    ad.a += base, ad.b += base;
    addDoor(plan, ad, level, margin, rng);
  }
  const auto walls = adjacencies(d.cells, 0.5f);
  for (const auto& [a, b] : d.open)
    for (const auto& ad : walls)
      if ((ad.a == a && ad.b == b) || (ad.a == b && ad.b == a)) {
        Door o;
        o.room_a = base + ad.a, o.room_b = base + ad.b, o.level = level, o.vertical = ad.vertical, o.line = ad.line;
        o.lo = ad.lo + 0.5f * t, o.hi = ad.hi - 0.5f * t;
        o.height = plan.wall_height, o.open = true;
        pushDoor(plan, o);
      }
  return base;
}

// One storey's draft on the frame: corridors, the stair cell (a room where a flight rises from
// this storey), rooms in the areas, suites, an open plan, a terrace or balcony.
bool drawStorey(const Frame& f, int level, int floors, const Program& prog, float door_len,
                const std::vector<Rect>& outdoors, Rng& rng, Draft& d, int& stair_cell) {
  const Frame::Storey& s = level == 0 ? f.ground : f.upper;
  for (const Rect& c : s.corridors) d.add(c, RoomType::kHallway);
  d.open = s.turns;
  stair_cell = -1;
  if (f.stair.area() > 0 && level < floors - 1) stair_cell = d.add(f.stair, RoomType::kStairs);
  if (!fillAreas(d, prog.day, s.day, true, rng)) return false;
  if (!fillAreas(d, prog.night, s.night, false, rng)) return false;
  if (s.hub_at_start) {
    const int day = touching(d, 0, s.start);
    if (day < 0 || !isDayHub(d.types[std::size_t(day)])) return false;
    d.open.push_back({day, 0});
  }
  carveSuites(d, door_len, rng);
  if (level == 0 && rng.chance(0.5)) openPlan(d);
  // A terrace off the living room on the ground, a balcony off a bedroom above.
  if (rng.chance(level == 0 ? 0.65 : 0.45)) {
    const RoomType from = level == 0 ? RoomType::kLivingRoom : RoomType::kBedroom;
    std::vector<Rect> others = outdoors;
    if (f.stair.area() > 0) others.push_back(f.stair);
    for (std::size_t i = 0; i < d.types.size() && d.outdoor < 0; ++i)
      if (d.types[i] == from && !d.carved(int(i)))
        addOutdoor(d, int(i), level == 0 ? RoomType::kTerrace : RoomType::kBalcony, others, rng);
  }
  return true;
}

// An L or winder stair in the well's interior `in` (the corridor north): up along one side
// (west, east when mirrored) from the foot floor to the far corner, a quarter landing there (or
// three winders round the inner corner), across the far (south) side, arriving on a walkway that
// runs back to the corridor above the floor beside the flights (`arrival`, to `north`).
void lFlights(Stair& st, const StairFit& fit, const Rect& in, float north) {
  const float r = fit.riser, g = kTread, w = fit.width, ys = in.y0;
  const bool winder = fit.shape == "winder";
  const int up = (fit.risers + 1) / 2, first = winder ? up - 2 : up - 1;
  const int second = fit.risers - 1 - first - (winder ? 3 : 1);
  // In the unmirrored frame x runs from in.x0; mirrored, x' = in.x0 + in.x1 - x.
  auto X = [&](float x) { return fit.east ? in.x0 + in.x1 - x : x; };
  auto rect = [&](float x0, float y0, float x1, float y1) {
    return Rect{std::min(X(x0), X(x1)), y0, std::max(X(x0), X(x1)), y1};
  };
  const float x0 = in.x0;
  for (int k = 1; k <= first; ++k)
    st.treads.push_back(
        {rect(x0, ys + w + float(first - k) * g, x0 + w, ys + w + float(first - k + 1) * g), st.z0 + float(k) * r, {}});
  int k = first;
  if (winder) {
    // Three winders round the inner corner P: risers radiating from it.
    const Vec2 P(x0 + w, ys + w), A(x0, ys + w), B(x0, ys), C(x0 + w, ys);
    const Vec2 Q1(x0, ys + 0.4f * w), Q2(x0 + 0.4f * w, ys);
    for (const auto& poly :
         {std::vector<Vec2>{P, A, Q1}, std::vector<Vec2>{P, Q1, B, Q2}, std::vector<Vec2>{P, Q2, C}}) {
      Stair::Tread tr;
      for (const Vec2& q : poly) tr.poly.push_back(Vec2(X(q.x()), q.y()));
      tr.poly = counterClockwise(std::move(tr.poly));
      tr.r = boundsOf(tr.poly), tr.top = st.z0 + float(++k) * r;
      st.treads.push_back(std::move(tr));
    }
  } else {
    st.treads.push_back({rect(x0, ys, x0 + w, ys + w), st.z0 + float(++k) * r, {}});
  }
  for (int j = 1; j <= second; ++j)
    st.treads.push_back(
        {rect(x0 + w + float(j - 1) * g, ys, x0 + w + float(j) * g, ys + w), st.z0 + float(++k) * r, {}});
  const float walk = x0 + w + float(second) * g;
  st.arrival = rect(walk, ys, in.x1, north);
}

// The flight from storey `level` up: its treads in the stairwell cell (whose north side opens
// onto the corridor), the openings at its foot and where it arrives, the rooms' heights.
void addFlight(FloorPlan& plan, const Frame& f, const StairFit& fit, int level, int room, int foot_corridor,
               int top_corridor, bool top_flight) {
  const float storey = plan.storeyHeight();
  Room& well = plan.rooms[std::size_t(room)];
  well.height = top_flight ? storey + plan.wall_height : storey;
  well.ceiling = top_flight;
  const Rect in = well.interior;
  Stair st;
  st.room = room, st.foot_room = foot_corridor, st.top_room = top_corridor;
  st.shape = fit.shape, st.risers = fit.risers, st.riser = fit.riser, st.tread = kTread, st.width = fit.width;
  st.z0 = well.floor_z, st.z1 = well.floor_z + storey;
  st.opening = f.stair;
  auto opening = [&](int lvl, float lo, float hi, float height) {
    Door o;
    o.room_a = room, o.room_b = lvl == level ? foot_corridor : top_corridor;  // the corridor is north
    o.level = lvl, o.vertical = false, o.line = f.stair.y1, o.lo = lo, o.hi = hi, o.height = height, o.open = true;
    return pushDoor(plan, o);
  };
  const float r = fit.riser, g = kTread, w = fit.width;
  if (fit.shape == "straight") {
    const int dir = fit.east ? 1 : -1;
    const float first = dir > 0 ? in.x0 + 0.9f : in.x1 - 0.9f;  // the first riser, after the foot landing
    for (int k = 1; k < fit.risers; ++k) {
      const float a = first + float(dir) * float(k - 1) * g, b = a + float(dir) * g;
      st.treads.push_back({Rect{std::min(a, b), in.y0, std::max(a, b), in.y0 + w}, st.z0 + float(k) * r, {}});
    }
    const float last = first + float(dir) * float(fit.risers - 1) * g;
    st.arrival = dir > 0 ? Rect{last, in.y0, in.x1, f.stair.y1} : Rect{in.x0, in.y0, last, f.stair.y1};
    st.foot_door =
        dir > 0 ? opening(level, in.x0, first, plan.wall_height) : opening(level, first, in.x1, plan.wall_height);
    st.top_door =
        dir > 0 ? opening(level + 1, last, in.x1, plan.wall_height) : opening(level + 1, in.x0, last, plan.wall_height);
    st.dir = dir, st.first_riser = first;
  } else if (fit.shape == "L" || fit.shape == "winder") {
    lFlights(st, fit, in, f.stair.y1);
    const Rect& walk = st.arrival;
    st.foot_door = opening(level, in.x0, in.x1, storey);
    st.top_door = opening(level + 1, walk.x0, walk.x1, plan.wall_height);
    st.dir = fit.east ? -1 : 1;
  } else if (fit.shape == "spiral") {
    // Clockwise from north (the corridor's side) round a post, 315 degrees in all: the foot
    // and the arrival both in the well's north-west, the arrival's triangle over the foot's.
    const Vec2 c = in.center();
    const float R = fit.width, post = 0.1f, sweep = 1.75f * float(M_PI), step = sweep / float(fit.risers - 1);
    const float a0 = 0.0f;
    for (int k = 1; k < fit.risers; ++k) {
      Stair::Tread tr;
      tr.poly = wedge(c, post, R, a0 + float(k - 1) * step, a0 + float(k) * step);
      tr.r = boundsOf(tr.poly), tr.top = st.z0 + float(k) * r;
      st.treads.push_back(std::move(tr));
    }
    // The arrival: from the last tread's edge (north-west) to north, out to the well's walls,
    // and on over the north wall's band to the corridor.
    const float h = 0.5f * in.width();
    st.arrival_poly = {c, Vec2(c.x(), f.stair.y1), Vec2(c.x() - h, f.stair.y1), Vec2(c.x() - h, c.y() + h)};
    st.foot_door = opening(level, in.x0, in.x1, storey);
    st.top_door = opening(level + 1, in.x0, in.x1, plan.wall_height);
    st.dir = 1;
  } else {
    // U: up (away from the corridor) on one side, a half landing, back on the other side,
    // arriving at the corridor of the storey above.
    const int up = (fit.risers + 1) / 2, back = fit.risers - up;
    const bool west_up = fit.east;
    const Rect a_side{in.x0, in.y0, in.x0 + w, in.y1}, b_side{in.x1 - w, in.y0, in.x1, in.y1};
    const Rect& A = west_up ? a_side : b_side;
    const Rect& B = west_up ? b_side : a_side;
    const float v0 = in.y1, land = v0 - float(up - 1) * g;
    for (int k = 1; k < up; ++k)
      st.treads.push_back({Rect{A.x0, v0 - float(k) * g, A.x1, v0 - float(k - 1) * g}, st.z0 + float(k) * r, {}});
    // The half landing reaches the well's far wall (a stair hall deeper than the flights
    // leaves no pit beyond it).
    st.treads.push_back({Rect{in.x0, in.y0, in.x1, land}, st.z0 + float(up) * r, {}});
    for (int j = 1; j < back; ++j)
      st.treads.push_back(
          {Rect{B.x0, land + float(j - 1) * g, B.x1, land + float(j) * g}, st.z0 + float(up + j) * r, {}});
    st.arrival = Rect{B.x0, land + float(back - 1) * g, B.x1, f.stair.y1};
    // Open to the corridor along the whole north side, floor to the floor above at the foot.
    st.foot_door = opening(level, in.x0, in.x1, storey);
    st.top_door = opening(level + 1, in.x0, in.x1, plan.wall_height);
    st.dir = west_up ? 1 : -1;
  }
  plan.stairs.push_back(std::move(st));
}

Rect boundsOf(const std::vector<Room>& rooms) {
  Rect b = rooms.front().cell;
  for (const Room& r : rooms)
    b = Rect{std::min(b.x0, r.cell.x0), std::min(b.y0, r.cell.y0), std::max(b.x1, r.cell.x1),
             std::max(b.y1, r.cell.y1)};
  return b;
}

// One attempt at the whole house; false when a rule fails (the caller draws again).
bool tryHouse(FloorPlan& plan, const std::string& shape, int floors, int n, Rng& rng) {
  const float t = plan.wall_thickness, door_len = plan.door_width + 2.0f * (0.5f * t + 0.3f);
  const float hw = snap(rng.uniform(1.2f, 1.45f));
  std::vector<Program> progs;
  for (int level = 0; level < floors; ++level) progs.push_back(drawProgram(level, floors, n, rng));
  StairFit fit;
  if (floors > 1) {
    // Stairs that stack (U, spiral) where a house has three storeys.
    const std::vector<std::string> shapes = {"straight", "U", "spiral", "L", "winder"};
    const int k = rng.weighted(floors > 2 ? std::vector<double>{0, 0.6, 0.4, 0, 0}
                                          : std::vector<double>{0.25, 0.25, 0.15, 0.2, 0.15});
    fit = fitStair(shapes[std::size_t(k)], plan.storeyHeight(), t, rng);
  }
  // The frame is sized for the largest storey's rooms.
  float day = total(progs[0].day), night = total(progs[0].night);
  for (int level = 1; level < floors; ++level) night = std::max(night, total(progs[std::size_t(level)].night) - day);
  Frame f;
  const StairFit* stair = floors > 1 ? &fit : nullptr;
  if (!(shape == "rectangle" ? rectangleFrame(day, night, hw, stair, rng, f)
                             : wingedFrame(day, night, hw, shape, stair, rng, f)))
    return false;
  plan.rooms.clear(), plan.doors.clear(), plan.stairs.clear();
  plan.levels = floors;
  std::vector<int> per_type(kRoomTypeCount, 0);  // room-name counters across the storeys
  std::vector<Rect> outdoors;
  std::vector<int> base(static_cast<std::size_t>(floors), 0), well(static_cast<std::size_t>(floors), -1);
  for (int level = 0; level < floors; ++level) {
    Draft d;
    int stair_cell = -1;
    if (!drawStorey(f, level, floors, progs[std::size_t(level)], door_len, outdoors, rng, d, stair_cell)) return false;
    if (d.outdoor >= 0) outdoors.push_back(d.cells[std::size_t(d.outdoor)]);
    base[std::size_t(level)] = addStorey(d, level, stair_cell, plan, per_type, rng);
    if (base[std::size_t(level)] < 0) return false;
    if (stair_cell >= 0) well[std::size_t(level)] = base[std::size_t(level)] + stair_cell;
  }
  for (int level = 0; level + 1 < floors; ++level) {
    const int foot = base[std::size_t(level)] + f.stair_corridor, top = base[std::size_t(level + 1)] + f.stair_corridor;
    addFlight(plan, f, fit, level, well[std::size_t(level)], foot, top, level + 2 == floors);
    // A stacked flight rises from the well's floor: the storey above has no floor there.
    if (level > 0) plan.rooms[std::size_t(well[std::size_t(level)])].floor = false;
  }
  return true;
}

}  // namespace

FloorPlan generateHomeLayout(const FloorPlanParams& p, Rng& rng) {
  if (p.floors < 0 || p.floors > 3)
    throw Error("--floors",
                "the homes generator makes 1 to 3 floors (0: drawn per house), got " + std::to_string(p.floors));
  FloorPlan plan;
  plan.generator = "homes";
  plan.wall_height = roundTo(rng.uniform(2.5f, 2.8f), 0.05f);
  plan.wall_thickness = roundTo(rng.uniform(0.10f, 0.20f), 0.01f);
  plan.door_width = 0.9f;
  // Passages between furniture are at least 0.75 m wide in German dwelling guidance (DIN 18011)
  // and corridors 0.9 m; at 0.6 m a bed's foot and a wardrobe left gaps the agent's 0.5 m body
  // could not be planned through (islands behind bedrooms in 3 of 110 houses).
  plan.route_width = 0.8f;
  plan.door_height = roundTo(rng.uniform(2.0f, 2.1f), 0.01f);
  const int n = rng.uniformInt(std::max(p.min_rooms, 4), std::max(p.max_rooms, 4));
  // Storeys drawn per house: one in a little over half, two in a third, three in one of eight.
  const int floors = p.floors > 0 ? p.floors : 1 + rng.weighted({0.55, 0.33, 0.12});
  const std::vector<std::string> shapes = {"rectangle", "L", "T", "U"};
  const std::string shape = shapes[std::size_t(rng.weighted({0.25, 0.35, 0.2, 0.2}))];
  for (int attempt = 0;; ++attempt) {
    Rng sub = rng.fork(std::uint64_t(attempt));
    // After many failures a rectangle, and every 200 one room fewer: a plan always comes out.
    const bool fallback = attempt >= 400;
    if (!tryHouse(plan, fallback ? "rectangle" : shape, floors, std::max(4, n - attempt / 200), sub)) continue;
    plan.shape = fallback ? "rectangle" : shape;
    plan.footprint = boundsOf(plan.rooms);
    plan.attempts = attempt + 1;
    return plan;
  }
}

}  // namespace emnav::scenes
