// Placement rules by room type (see furniture.h): each room's pieces are made from the kind
// table (furniture_kinds.h) and placed against walls, beside, in front of or above one
// another, each kept only when the room's doors stay clear and connected (room_grid.h).
#include "scenes/furniture.h"

#include "scenes/furniture_kinds.h"

#include <algorithm>
#include <cmath>

namespace emnav::scenes {
namespace {

// One room being furnished: its door zones and door seeds, and the items placed so far.
struct Ctx {
  const FloorPlan& plan;
  const Room& room;
  const HouseStyle& style;
  Rng& rng;
  Rect in;
  std::vector<Rect> zones;
  std::vector<Vec2> seeds;
  std::vector<Item> items;
  std::size_t base_free = 0;
  bool essential = false;           // the room's defining pieces need only keep the doors connected
  float radius = kPlacementRadius;  // of the disc that must pass between the doors (route_width / 2)
};

float rnd(Ctx& c, float a, float b) { return c.rng.uniform(a, b); }

// A new item of kind (or preset) `cat` with sizes and paints drawn for it (placement comes later).
Item make(Ctx& c, const std::string& cat, int variant = -1) {
  return makeItem(cat, c.plan, c.room, c.style, c.rng, variant);
}

// Footprint against wall `side` (0 south, 1 east, 2 north, 3 west) at fraction t along it.
void onWall(const Ctx& c, Item& it, int side, float t) {
  const Rect& I = c.in;
  const float gap = 0.005f;
  it.quarter = side;
  Vec2 ctr;
  if (side == 0 || side == 2) {
    const float x = I.x0 + 0.5f * it.w + t * std::max(0.0f, I.width() - it.w);
    ctr = {x, side == 0 ? I.y0 + gap + 0.5f * it.d : I.y1 - gap - 0.5f * it.d};
  } else {
    const float y = I.y0 + 0.5f * it.w + t * std::max(0.0f, I.height() - it.w);
    ctr = {side == 3 ? I.x0 + gap + 0.5f * it.d : I.x1 - gap - 0.5f * it.d, y};
  }
  it.footprint = footprintAt(ctr, side, it.w, it.d);
}

bool inside(const Rect& in, const Rect& r) {
  const float e = 1e-4f;
  return r.x0 >= in.x0 - e && r.y0 >= in.y0 - e && r.x1 <= in.x1 + e && r.y1 <= in.y1 + e;
}

// Every door's spot reached from the first's by a disc of `radius`; the flood, or empty if not.
std::vector<std::uint8_t> doorsJoined(const Ctx& c, const std::vector<Rect>& obstacles, float radius, RoomGrid& g) {
  g = roomGrid(c.in, obstacles, radius);
  auto seen = floodFrom(g, c.seeds[0]);
  if (seen.empty()) return seen;
  for (const Vec2& s : c.seeds) {
    int i, j;
    if (!g.cellOf(s, i, j) || !seen[std::size_t(j) * g.nx + i]) return {};
  }
  return seen;
}

// The doors joined (by the route's disc where the room is walked through) and no pocket of
// floor the doors do not reach.
bool walkable(Ctx& c, const std::vector<Rect>& obstacles, std::size_t* reached_out = nullptr) {
  if (c.seeds.empty()) return true;
  RoomGrid g;
  if (c.radius > kPlacementRadius && doorsJoined(c, obstacles, c.radius, g).empty()) return false;
  const auto seen = doorsJoined(c, obstacles, kPlacementRadius, g);
  if (seen.empty()) return false;
  std::size_t n = 0;
  for (auto v : seen) n += v;
  if (reached_out) *reached_out = n;
  // Pockets: cells the agent's own radius leaves free, away from everything reached.
  const RoomGrid a = roomGrid(c.in, obstacles, kAgentRadius);
  std::size_t pocket = 0;
  const std::size_t max_pocket = std::size_t(kMaxPocketArea / (kGridCell * kGridCell));
  for (int j = 0; j < a.ny; ++j)
    for (int i = 0; i < a.nx; ++i) {
      if (!a.free[std::size_t(j) * a.nx + i]) continue;
      int gi, gj;
      g.cellOf(a.center(i, j), gi, gj);
      bool near = false;
      for (int dj = -2; dj <= 2 && !near; ++dj)
        for (int di = -2; di <= 2 && !near; ++di) {
          const int x = gi + di, y = gj + dj;
          near = x >= 0 && y >= 0 && x < g.nx && y < g.ny && seen[std::size_t(y) * g.nx + x];
        }
      if (!near && ++pocket > max_pocket) return false;
    }
  return true;
}

// Valid: inside the room, clear of door zones, no 3D overlap, doors still connected and
// at least a third of the room still reachable.
bool tryAdd(Ctx& c, const Item& it) {
  if (!inside(c.in, it.footprint)) return false;
  const bool rug = it.category == "rug";
  if (!rug)
    for (const Rect& z : c.zones)
      if (z.overlaps(it.footprint, 1e-3f)) return false;
  for (const Item& o : c.items) {
    if ((o.category == "rug") != rug) continue;
    if (!o.footprint.overlaps(it.footprint, 2e-3f)) continue;
    if (it.z0 < o.top() - 2e-3f && o.z0 < it.top() - 2e-3f) return false;
  }
  if (it.obstacle()) {
    std::vector<Rect> obs;
    for (const Item& o : c.items)
      if (o.obstacle()) obs.push_back(o.footprint);
    obs.push_back(it.footprint);
    std::size_t reached = 0;
    if (!walkable(c, obs, &reached)) return false;
    if (!c.essential && c.base_free > 0 && reached * 3 < c.base_free) return false;
  }
  c.items.push_back(it);
  return true;
}

std::vector<int> allSides(Ctx& c) {
  std::vector<int> s = {0, 1, 2, 3};
  c.rng.shuffle(s);
  return s;
}

// Against some wall: random tries (a third at corners), then a scan.
Item* placeWall(Ctx& c, Item it, std::vector<int> sides = {}) {
  if (sides.empty()) sides = allSides(c);
  for (int k = 0; k < 20; ++k) {
    const int side = sides[std::size_t(c.rng.uniformInt(0, int(sides.size()) - 1))];
    const double u = c.rng.uniform();
    const float t = u < 0.17 ? 0.0f : u < 0.33 ? 1.0f : float(c.rng.uniform());
    onWall(c, it, side, t);
    if (tryAdd(c, it)) return &c.items.back();
  }
  for (int side : sides)
    for (int k = 0; k <= 16; ++k) {
      onWall(c, it, side, float(k) / 16.0f);
      if (tryAdd(c, it)) return &c.items.back();
    }
  return nullptr;
}

// A room's defining piece: narrower versions are tried when the full size does not fit.
Item* placeEssential(Ctx& c, Item it, float min_w) {
  for (int k = 0; k < 4; ++k) {
    if (Item* p = placeWall(c, it)) return p;
    if (it.w <= min_w + 1e-4f) break;
    it.w = std::max(min_w, it.w * 0.85f);
  }
  return nullptr;
}

Item* placeAt(Ctx& c, Item it, const Vec2& ctr, int quarter) {
  it.quarter = quarter & 3;
  it.footprint = footprintAt(ctr, it.quarter, it.w, it.d);
  if (tryAdd(c, it)) return &c.items.back();
  return nullptr;
}

// Free-standing near the room centre, long side along the room's long side.
Item* placeCenter(Ctx& c, Item it) {
  const Vec2 ctr = c.in.center();
  const int q = c.in.width() >= c.in.height() ? 0 : 1;
  for (int k = 0; k < 16; ++k) {
    const float j = 0.12f * float(k);
    const Vec2 off = k == 0 ? Vec2(0, 0) : Vec2(c.rng.uniform(-j, j), c.rng.uniform(-j, j));
    if (Item* p = placeAt(c, it, ctr + off, q)) return p;
  }
  return nullptr;
}

Vec2 centerOf(const Item& it) { return it.footprint.center(); }

// In front of `a` at `gap`; facing it (chairs at a desk) or the same way (a coffee table).
Item* placeInFront(Ctx& c, const Item& a, Item it, float gap, bool face) {
  const Vec2 f = frontDir(a.quarter);
  const Vec2 ctr = centerOf(a) + f * (0.5f * a.d + gap + 0.5f * it.d);
  return placeAt(c, it, ctr, face ? a.quarter + 2 : a.quarter);
}

// Beside `a` on the same wall (side -1 left, +1 right), backs aligned.
Item* placeBeside(Ctx& c, const Item& a, Item it, int side, float gap) {
  const Vec2 ctr = centerOf(a) + rightDir(a.quarter) * (side * (0.5f * a.w + gap + 0.5f * it.w)) +
                   frontDir(a.quarter) * (0.5f * (it.d - a.d));
  return placeAt(c, it, ctr, a.quarter);
}

// On the wall behind `a`, centred on it (a painting over a sofa, a mirror over a sink).
Item* placeAbove(Ctx& c, const Item& a, Item it) {
  const Vec2 ctr = centerOf(a) + frontDir(a.quarter) * (0.5f * (it.d - a.d));
  return placeAt(c, it, ctr, a.quarter);
}

// On the opposite wall, facing `a` (a tv across from the sofa).
Item* placeOpposite(Ctx& c, const Item& a, Item it) {
  const int side = (a.quarter + 2) & 3;
  const Vec2 ac = centerOf(a);
  const bool along_x = side == 0 || side == 2;
  const float span = along_x ? c.in.width() - it.w : c.in.height() - it.w;
  const float t0 = along_x ? (ac.x() - 0.5f * it.w - c.in.x0) : (ac.y() - 0.5f * it.w - c.in.y0);
  for (float dt : {0.0f, 0.3f, -0.3f, 0.6f, -0.6f}) {
    if (span <= 0) break;
    Item cand = it;
    onWall(c, cand, side, std::clamp((t0 + dt) / span, 0.0f, 1.0f));
    if (tryAdd(c, cand)) return &c.items.back();
  }
  return nullptr;
}

void placeHanging(Ctx& c, const std::string& cat, int count) {
  for (int i = 0; i < count; ++i) placeWall(c, make(c, cat));
}

void chairsAround(Ctx& c, const Item& table, int max_chairs) {
  const Vec2 ct = centerOf(table);
  const int q = table.quarter;
  const Vec2 f = frontDir(q), rt = rightDir(q);
  const int per_side = std::max(1, std::min(3, int(table.w / 0.62f)));
  Item proto = make(c, "chair");
  int placed = 0;
  for (int s : {1, -1})
    for (int k = 0; k < per_side && placed < max_chairs; ++k) {
      const float off = (float(k) - 0.5f * float(per_side - 1)) * (table.w / per_side);
      const Vec2 ctr = ct + rt * off + f * (s * (0.5f * table.d + 0.04f + 0.5f * proto.d));
      if (placeAt(c, proto, ctr, s > 0 ? q + 2 : q)) ++placed;
    }
  for (int s : {1, -1}) {
    if (placed >= max_chairs || table.w < 1.5f) break;
    const Vec2 ctr = ct + rt * (s * (0.5f * table.w + 0.04f + 0.5f * proto.d));
    if (placeAt(c, proto, ctr, s > 0 ? q + 1 : q + 3)) ++placed;
  }
}

// Units side by side along the longest free walls, from a corner.
void kitchenRun(Ctx& c) {
  std::vector<std::string> units;
  units.push_back("fridge");
  const float longest = std::max(c.in.width(), c.in.height());
  const int counters = std::max(2, std::min(5, int((longest - 1.8f) / 0.7f)));
  for (int i = 0; i < counters; ++i) units.push_back("counter");
  const int sink_at = 1 + c.rng.uniformInt(0, counters / 2);
  units.insert(units.begin() + sink_at, "kitchen sink");
  units.insert(units.begin() + std::min<int>(int(units.size()), sink_at + 2), "stove");
  if (c.rng.chance(0.5)) std::reverse(units.begin(), units.end());
  std::vector<int> sides = {0, 1, 2, 3};
  std::stable_sort(sides.begin(), sides.end(), [&](int a, int b) {
    const float la = (a & 1) ? c.in.height() : c.in.width(), lb = (b & 1) ? c.in.height() : c.in.width();
    return la > lb;
  });
  if (c.rng.chance(0.5) && std::abs(c.in.width() - c.in.height()) < 0.5f) std::swap(sides[0], sides[1]);
  std::size_t next = 0;
  std::vector<const Item*> counters_placed;
  for (int si = 0; si < 4 && next < units.size(); ++si) {
    const int side = sides[std::size_t(si)];
    const float len = (side & 1) ? c.in.height() : c.in.width();
    const bool reverse = c.rng.chance(0.5);
    float cursor = 0;
    while (next < units.size()) {
      Item it = make(c, units[next]);
      if (cursor + it.w > len + 1e-4f) break;
      const float t = len - it.w > 1e-4f ? cursor / (len - it.w) : 0.0f;
      onWall(c, it, side, reverse ? 1.0f - t : t);
      if (tryAdd(c, it)) {
        cursor += it.w;
        ++next;
      } else {
        cursor += 0.05f;
      }
    }
  }
  // A kitchen has a fridge and a stove even when no wall took the whole run.
  // Plain counters give way to it, last placed first.
  for (const char* must : {"fridge", "stove", "kitchen sink"}) {
    const std::string cat = std::string(must) == "kitchen sink" ? "sink" : must;
    auto has = [&] {
      return std::any_of(c.items.begin(), c.items.end(), [&](const Item& i) { return i.category == cat; });
    };
    while (!has() && !placeWall(c, make(c, must))) {
      auto last = std::find_if(c.items.rbegin(), c.items.rend(), [](const Item& i) { return i.category == "counter"; });
      if (last == c.items.rend()) break;
      c.items.erase(std::next(last).base());
    }
  }
  // Wall cabinets over some counters.
  const std::size_t n = c.items.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (c.items[i].category != "counter" || !c.rng.chance(0.6)) continue;
    Item cab = make(c, "wall cabinet");
    cab.w = c.items[i].w;
    cab.z0 = 1.45f;
    const Item anchor = c.items[i];
    placeAbove(c, anchor, cab);
  }
}

// One function per room type: its defining piece first (c.essential: placed even where the
// room is tight), then what such a room may have, each drawn in a fixed order from c.rng.
void furnishLivingRoom(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  c.essential = true;
  const Item* sofa = placeEssential(c, make(c, "sofa"), 1.3f);
  c.essential = false;
  if (sofa) {
    const Item s = *sofa;
    const Item* table = maybe(0.9) ? placeInFront(c, s, make(c, "coffee table"), rnd(c, 0.35f, 0.5f), false) : nullptr;
    if (table && maybe(0.6)) {
      Item rug = make(c, "rug");
      placeAt(c, rug, centerOf(*table), table->quarter);
    }
    if (maybe(0.85)) {
      if (const Item* stand = placeOpposite(c, s, make(c, "tv stand"))) {
        Item tv = make(c, "tv");
        tv.w = std::min(tv.w, stand->w - 0.1f);
        tv.z0 = stand->top();
        placeAt(c, tv, centerOf(*stand), stand->quarter);
      }
    }
    if (maybe(0.8)) {
      Item art = make(c, "painting");
      art.z0 = std::max(art.z0, s.top() + 0.3f);
      placeAbove(c, s, art);
    }
    if (maybe(0.5)) placeBeside(c, s, make(c, "side table"), maybe(0.5) ? 1 : -1, 0.05f);
  }
  const int chairs = c.rng.uniformInt(0, 2);
  for (int i = 0; i < chairs; ++i) placeWall(c, make(c, "armchair"));
  if (maybe(0.6)) placeWall(c, make(c, "bookshelf"));
  if (maybe(0.8)) placeWall(c, make(c, "plant"));
  if (maybe(0.6)) placeWall(c, make(c, "lamp"));
  placeHanging(c, "painting", c.rng.uniformInt(0, 2));
}

void furnishKitchen(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  c.essential = true;
  kitchenRun(c);
  c.essential = false;
  if (c.in.area() > 11.0f && maybe(0.5)) {
    Item t = make(c, "dining table", 0);
    t.w = rnd(c, 1.0f, 1.3f), t.d = rnd(c, 0.7f, 0.8f);
    if (const Item* tp = placeCenter(c, t)) {
      const Item table = *tp;
      chairsAround(c, table, 2);
    }
  }
  if (maybe(0.4)) placeWall(c, make(c, "plant"));
  if (maybe(0.3)) placeHanging(c, "painting", 1);
}

void furnishDiningRoom(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  if (const Item* tp = placeCenter(c, make(c, "dining table"))) {
    const Item table = *tp;
    chairsAround(c, table, 6);
    if (maybe(0.4)) {
      Item rug = make(c, "rug");
      rug.w = table.w + 1.0f, rug.d = table.d + 1.0f;
      placeAt(c, rug, centerOf(table), table.quarter);
    }
  }
  if (maybe(0.7)) {
    if (const Item* cab = placeWall(c, make(c, "cabinet", c.rng.chance(0.5) ? 0 : 2))) {
      const Item cb = *cab;
      if (maybe(0.6)) {
        Item art = make(c, "painting");
        art.z0 = std::max(art.z0, cb.top() + 0.3f);
        placeAbove(c, cb, art);
      }
    }
  }
  placeHanging(c, "painting", c.rng.uniformInt(1, 2));
  if (maybe(0.6)) placeWall(c, make(c, "plant"));
  if (maybe(0.3)) placeWall(c, make(c, "lamp"));
}

void furnishBedroom(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  c.essential = true;
  Item bed = make(c, "bed");
  const Item* bp = nullptr;
  // Headboard against a wall, not in a corner first (room for nightstands).
  for (int k = 0; k < 12 && !bp; ++k) {
    onWall(c, bed, c.rng.uniformInt(0, 3), c.rng.uniform(0.3f, 0.7f));
    if (tryAdd(c, bed)) bp = &c.items.back();
  }
  if (!bp) bp = placeEssential(c, bed, 0.9f);
  c.essential = false;
  if (bp) {
    const Item b = *bp;
    for (int s : {-1, 1})
      if (maybe(0.85)) placeBeside(c, b, make(c, "nightstand"), s, 0.03f);
    if (maybe(0.6)) {
      Item art = make(c, "painting");
      art.z0 = std::max(art.z0, b.top() + 0.25f);
      placeAbove(c, b, art);
    }
    if (maybe(0.35)) placeInFront(c, b, make(c, "rug"), -0.6f, false);
  }
  if (maybe(0.9)) placeWall(c, make(c, "wardrobe"));
  if (maybe(0.5)) {
    if (const Item* dr = placeWall(c, make(c, "dresser"))) {
      const Item d = *dr;
      if (maybe(0.5)) {
        Item m = make(c, "mirror");
        m.z0 = d.top() + 0.15f;
        placeAbove(c, d, m);
      }
    }
  }
  if (maybe(0.3)) {
    if (const Item* dk = placeWall(c, make(c, "desk"))) {
      const Item d = *dk;
      placeInFront(c, d, make(c, "chair"), 0.03f, true);
    }
  }
  if (maybe(0.35)) placeWall(c, make(c, "plant"));
  if (maybe(0.3)) placeWall(c, make(c, "lamp"));
  if (maybe(0.4)) placeHanging(c, "painting", 1);
}

void furnishBathroom(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  c.essential = true;
  placeWall(c, make(c, "toilet"));
  c.essential = false;
  if (const Item* s = placeEssential(c, make(c, "sink"), 0.45f)) {
    const Item sk = *s;
    Item m = make(c, "mirror");
    m.z0 = sk.top() + 0.2f;
    placeAbove(c, sk, m);
  }
  const bool tub =
      std::min(c.in.width(), c.in.height()) > 1.9f && std::max(c.in.width(), c.in.height()) > 2.2f && maybe(0.6);
  Item wet = make(c, tub ? "bathtub" : "shower");
  // Tubs and showers go in a corner.
  const Item* wp = nullptr;
  for (int side : allSides(c)) {
    for (float t : {0.0f, 1.0f}) {
      onWall(c, wet, side, t);
      if (tryAdd(c, wet)) {
        wp = &c.items.back();
        break;
      }
    }
    if (wp) break;
  }
  if (!wp && tub) placeWall(c, make(c, "shower"));
  if (maybe(0.3)) placeWall(c, make(c, "washing machine"));
  if (maybe(0.3)) placeWall(c, make(c, "laundry basket"));
  if (maybe(0.3)) {  // a wall cabinet
    Item cab = make(c, "cabinet", 1);
    cab.z0 = 1.5f;
    placeWall(c, cab);
  }
  if (maybe(0.2)) placeWall(c, make(c, "plant"));
}

void furnishToilet(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  c.essential = true;
  placeWall(c, make(c, "toilet"));
  c.essential = false;
  if (maybe(0.85)) {
    Item s = make(c, "sink", 1);
    s.w = rnd(c, 0.45f, 0.55f), s.d = 0.4f;
    if (const Item* sp = placeWall(c, s)) {
      const Item sk = *sp;
      Item m = make(c, "mirror");
      m.z0 = sk.top() + 0.2f;
      m.w = std::min(m.w, 0.5f);
      placeAbove(c, sk, m);
    }
  }
  if (maybe(0.3)) placeHanging(c, "painting", 1);
  if (maybe(0.3)) placeWall(c, make(c, "plant"));
}

void furnishOffice(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  if (const Item* dk = placeWall(c, make(c, "desk"))) {
    const Item d = *dk;
    placeInFront(c, d, make(c, "office chair"), 0.03f, true);
  }
  const int shelves = c.rng.uniformInt(1, 2);
  for (int i = 0; i < shelves; ++i) placeWall(c, make(c, "bookshelf"));
  if (maybe(0.5)) placeWall(c, make(c, "cabinet", 2));
  if (maybe(0.3)) placeWall(c, make(c, "armchair"));
  if (maybe(0.6)) placeWall(c, make(c, "plant"));
  if (maybe(0.5)) placeWall(c, make(c, "lamp"));
  if (maybe(0.5)) placeHanging(c, "painting", 1);
}

void furnishHallway(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  placeHanging(c, "painting", c.rng.uniformInt(1, 3));
  // The homes generator's corridors (1.2-1.45 m) are kept clear: pictures on the walls only.
  if (c.plan.generator == "homes" && std::min(c.in.width(), c.in.height()) < 1.5f) return;
  if (maybe(0.5)) {
    Item p = make(c, "plant");
    p.w = p.d = 0.35f;
    placeWall(c, p);
  }
  if (maybe(0.4)) {
    Item t = make(c, "side table");
    t.w = rnd(c, 0.7f, 1.0f), t.d = 0.3f, t.variant = 0;
    placeWall(c, t);
  }
  if (maybe(0.3)) placeWall(c, make(c, "shoe rack"));
  if (maybe(0.3)) placeHanging(c, "mirror", 1);
}

void furnishLaundryRoom(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  if (const Item* wm = placeWall(c, make(c, "washing machine"))) {
    const Item w = *wm;
    if (maybe(0.8) && !placeBeside(c, w, make(c, "dryer"), maybe(0.5) ? 1 : -1, 0.02f)) placeWall(c, make(c, "dryer"));
  }
  if (maybe(0.5)) placeWall(c, make(c, "sink", 1));
  if (maybe(0.6)) placeWall(c, make(c, "shelf"));
  if (maybe(0.8)) placeWall(c, make(c, "laundry basket"));
  if (maybe(0.5)) {
    Item cab = make(c, "cabinet", 1);
    cab.z0 = 1.5f;
    placeWall(c, cab);
  }
}

void furnishCloset(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  const int shelves = c.rng.uniformInt(1, 3);
  for (int i = 0; i < shelves; ++i) placeWall(c, make(c, "shelf"));
  if (maybe(0.5)) placeWall(c, make(c, "wardrobe"));
  if (maybe(0.4)) placeWall(c, make(c, "laundry basket"));
  if (maybe(0.3)) placeHanging(c, "mirror", 1);
}

void furnishEntryway(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  if (maybe(0.9)) placeWall(c, make(c, "shoe rack"));
  if (maybe(0.8)) placeWall(c, make(c, "coat rack"));
  if (maybe(0.5)) placeWall(c, make(c, "bench"));
  if (maybe(0.6)) placeHanging(c, "mirror", 1);
  if (maybe(0.5)) placeWall(c, make(c, "plant"));
  if (maybe(0.3)) placeHanging(c, "painting", 1);
}

void furnishOutdoors(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  const int plants = c.rng.uniformInt(1, 3);
  for (int i = 0; i < plants; ++i) placeWall(c, make(c, "plant"));
  if (maybe(0.6)) placeWall(c, make(c, "bench"));
  if (maybe(0.4)) placeWall(c, make(c, "chair"));
}

void furnish(Ctx& c) {
  switch (c.room.type) {
    case RoomType::kLivingRoom: furnishLivingRoom(c); break;
    case RoomType::kKitchen: furnishKitchen(c); break;
    case RoomType::kDiningRoom: furnishDiningRoom(c); break;
    case RoomType::kBedroom: furnishBedroom(c); break;
    case RoomType::kBathroom: furnishBathroom(c); break;
    case RoomType::kToilet: furnishToilet(c); break;
    case RoomType::kOffice: furnishOffice(c); break;
    case RoomType::kHallway: furnishHallway(c); break;
    case RoomType::kLaundryRoom: furnishLaundryRoom(c); break;
    case RoomType::kCloset: furnishCloset(c); break;
    case RoomType::kEntryway: furnishEntryway(c); break;
    case RoomType::kTerrace:
    case RoomType::kBalcony: furnishOutdoors(c); break;
    case RoomType::kStairs: break;
  }
}

}  // namespace

std::vector<Item> furnishRoom(const FloorPlan& plan, int room, const HouseStyle& style, Rng& rng) {
  const Room& r = plan.rooms[std::size_t(room)];
  Ctx c{plan, r, style, rng, r.interior, {}, {}, {}, 0};
  for (int di : r.doors) {
    const Door& d = plan.doors[std::size_t(di)];
    c.zones.push_back(d.clearZone(room, plan.wall_thickness, kDoorClearDepth, 0.1f));
    c.seeds.push_back(doorSeed(plan, d, room));
  }
  // A room walked through keeps the plan's route between its doors, where its empty floor has
  // one (a door beside a corner may not).
  if (c.seeds.size() > 1 && plan.route_width > 2 * kPlacementRadius) {
    c.radius = 0.5f * plan.route_width;
    if (!walkable(c, {})) c.radius = kPlacementRadius;
  }
  walkable(c, {}, &c.base_free);
  furnish(c);
  return c.items;
}

}  // namespace emnav::scenes
