#include "scenes/plan_parts.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace emnav::scenes {

namespace plan_parts {

float roundTo(float v, float step) { return std::round(v / step) * step; }

void drawRoomTypes(std::vector<RoomTypeDraw>& pool, int n, Rng& rng, std::vector<RoomType>& types) {
  while (int(types.size()) < n) {
    std::vector<double> w;
    for (const auto& p : pool) w.push_back(p.cap > 0 ? p.w : 0.0);
    if (std::accumulate(w.begin(), w.end(), 0.0) <= 0) break;
    const int i = rng.weighted(w);
    types.push_back(pool[std::size_t(i)].t);
    --pool[std::size_t(i)].cap;
  }
}

float roomArea(RoomType t, Rng& rng) {
  switch (t) {
    case RoomType::kLivingRoom: return rng.uniform(16.0f, 28.0f);
    case RoomType::kKitchen: return rng.uniform(8.0f, 14.0f);
    case RoomType::kDiningRoom: return rng.uniform(9.0f, 15.0f);
    case RoomType::kBedroom: return rng.uniform(9.0f, 16.0f);
    case RoomType::kBathroom: return rng.uniform(4.5f, 7.5f);
    case RoomType::kToilet: return rng.uniform(3.0f, 4.0f);
    case RoomType::kOffice: return rng.uniform(7.0f, 11.0f);
    case RoomType::kLaundryRoom: return rng.uniform(3.5f, 6.0f);
    case RoomType::kCloset: return rng.uniform(3.0f, 4.5f);
    case RoomType::kEntryway: return rng.uniform(3.5f, 6.0f);
    default: return 4.0f;
  }
}

float minDimension(RoomType t) {
  switch (t) {
    case RoomType::kLivingRoom: return 3.2f;
    case RoomType::kBedroom: return 2.6f;
    case RoomType::kDiningRoom: return 2.8f;
    case RoomType::kKitchen: return 2.4f;
    case RoomType::kOffice: return 2.4f;
    case RoomType::kHallway: return 1.3f;
    case RoomType::kBathroom: return 1.8f;
    default: return 1.6f;
  }
}

// Recursive area-weighted split with a small search: every cut of the (shuffled) list into
// two runs, in both directions, is scored; the three best (with noise, for variety) are
// followed down and the split whose rooms end up squarest and wide enough wins. Returns the
// summed cost of the rooms (aspect ratio, +20 per room narrower than its minimum).
float splitRooms(const std::vector<int>& ids, const std::vector<Want>& rooms, const Rect& r, Rng& rng,
                 std::vector<Rect>& cells) {
  if (ids.size() == 1) {
    cells[std::size_t(ids[0])] = r;
    const float mn = std::min(r.width(), r.height()), mx = std::max(r.width(), r.height());
    return mx / std::max(mn, 1e-3f) + (mn < minDimension(rooms[std::size_t(ids[0])].type) ? 20.0f : 0.0f);
  }
  float total = 0;
  for (int i : ids) total += rooms[std::size_t(i)].area;
  struct Cand {
    float cost;
    std::size_t k;
    Rect a, b;
  };
  std::vector<Cand> cands;
  float acc = 0;
  for (std::size_t k = 1; k < ids.size(); ++k) {
    acc += rooms[std::size_t(ids[k - 1])].area;
    const float f = acc / total;
    for (int o = 0; o < 2; ++o) {
      Rect a = r, b = r;
      if (o == 0) {
        const float x = roundTo(r.x0 + f * r.width(), 0.05f);
        a.x1 = x, b.x0 = x;
      } else {
        const float y = roundTo(r.y0 + f * r.height(), 0.05f);
        a.y1 = y, b.y0 = y;
      }
      // Quick score: the thinner child's aspect, thin strips heavily penalised.
      const float mn = std::min({a.width(), a.height(), b.width(), b.height()});
      const float asp = std::max(std::max(a.width(), a.height()) / std::max(1e-3f, std::min(a.width(), a.height())),
                                 std::max(b.width(), b.height()) / std::max(1e-3f, std::min(b.width(), b.height())));
      cands.push_back({asp + (mn < 1.6f ? 20.0f : 0.0f) + rng.uniform(0.0f, 0.5f), k, a, b});
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.cost < y.cost; });
  const std::size_t tries = std::min<std::size_t>(cands.size(), ids.size() > 4 ? 2 : 3);
  float best = 1e30f;
  std::vector<Rect> best_cells;
  for (std::size_t c = 0; c < tries; ++c) {
    std::vector<Rect> tmp = cells;
    const auto& cd = cands[c];
    std::vector<int> ia(ids.begin(), ids.begin() + long(cd.k)), ib(ids.begin() + long(cd.k), ids.end());
    const float cost = splitRooms(ia, rooms, cd.a, rng, tmp) + splitRooms(ib, rooms, cd.b, rng, tmp);
    if (cost < best) best = cost, best_cells = std::move(tmp);
  }
  cells = std::move(best_cells);
  return best;
}

std::vector<Adjacency> adjacencies(const std::vector<Rect>& cells, float min_len) {
  std::vector<Adjacency> out;
  const float eps = 1e-3f;
  for (int i = 0; i < int(cells.size()); ++i)
    for (int j = 0; j < int(cells.size()); ++j) {
      if (i == j) continue;
      const Rect& a = cells[std::size_t(i)];
      const Rect& b = cells[std::size_t(j)];
      if (std::abs(a.x1 - b.x0) < eps) {
        const float lo = std::max(a.y0, b.y0), hi = std::min(a.y1, b.y1);
        if (hi - lo >= min_len) out.push_back({i, j, true, a.x1, lo, hi});
      }
      if (std::abs(a.y1 - b.y0) < eps) {
        const float lo = std::max(a.x0, b.x0), hi = std::min(a.x1, b.x1);
        if (hi - lo >= min_len) out.push_back({i, j, false, a.y1, lo, hi});
      }
    }
  return out;
}

namespace {

double hubScore(RoomType u, RoomType v) {
  if (isLeafRoom(u)) return -1e9;
  double s = 0;
  switch (u) {
    case RoomType::kHallway: s = 10; break;
    case RoomType::kEntryway: s = 8; break;
    case RoomType::kLivingRoom: s = 8; break;
    case RoomType::kDiningRoom: s = 6; break;
    case RoomType::kKitchen: s = 4; break;
    case RoomType::kOffice: s = 1; break;
    case RoomType::kBedroom: s = 0.5; break;
    default: s = 2; break;
  }
  auto pair = [&](RoomType a, RoomType b) { return (u == a && v == b) || (u == b && v == a); };
  if (u == RoomType::kBedroom && v == RoomType::kCloset) s += 12;
  if (u == RoomType::kBedroom && v == RoomType::kBathroom) s += 2;
  if (u == RoomType::kKitchen && v == RoomType::kLaundryRoom) s += 6;
  if (u == RoomType::kKitchen && v == RoomType::kToilet) s -= 3;
  if (pair(RoomType::kKitchen, RoomType::kDiningRoom)) s += 6;
  if (pair(RoomType::kLivingRoom, RoomType::kDiningRoom)) s += 4;
  if (pair(RoomType::kEntryway, RoomType::kLivingRoom) || pair(RoomType::kEntryway, RoomType::kHallway)) s += 3;
  if (u == RoomType::kHallway && (v == RoomType::kBathroom || v == RoomType::kToilet)) s += 3;
  return s;
}

bool isPublic(RoomType t) {
  return t == RoomType::kLivingRoom || t == RoomType::kKitchen || t == RoomType::kDiningRoom ||
         t == RoomType::kHallway || t == RoomType::kEntryway;
}

}  // namespace

// Prim's spanning tree over the shared walls of `cells` long enough for a door (hubs first,
// leaf rooms stay leaves; rooted at a hallway, entryway or living room), plus up to two
// loops between public rooms. False when no tree exists.
bool chooseDoors(const std::vector<Rect>& cells, const std::vector<RoomType>& types, float min_len, Rng& rng,
                 std::vector<Adjacency>& out, const std::vector<std::pair<int, int>>& joined) {
  const auto adj = adjacencies(cells, min_len);
  const int n = int(cells.size());
  int root = 0;
  for (RoomType pref : {RoomType::kHallway, RoomType::kEntryway, RoomType::kLivingRoom}) {
    auto it = std::find(types.begin(), types.end(), pref);
    if (it != types.end()) {
      root = int(it - types.begin());
      break;
    }
  }
  std::vector<char> in_tree(std::size_t(n), 0);
  // A room enters the tree with every room joined to it (open links need no door).
  int added = 0;
  auto enter = [&](int r) {
    std::vector<int> stack = {r};
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      if (in_tree[std::size_t(u)]) continue;
      in_tree[std::size_t(u)] = 1, ++added;
      for (const auto& [a, b] : joined)
        if (a == u || b == u) stack.push_back(a == u ? b : a);
    }
  };
  enter(root);
  std::vector<int> chosen;  // indices into adj
  while (added < n) {
    int best = -1;
    double best_score = -1e8;
    for (int e = 0; e < int(adj.size()); ++e) {
      const auto& ad = adj[std::size_t(e)];
      int u = -1, v = -1;
      if (in_tree[std::size_t(ad.a)] && !in_tree[std::size_t(ad.b)])
        u = ad.a, v = ad.b;
      else if (in_tree[std::size_t(ad.b)] && !in_tree[std::size_t(ad.a)])
        u = ad.b, v = ad.a;
      else
        continue;
      const double s = hubScore(types[std::size_t(u)], types[std::size_t(v)]) + rng.uniform(0.0f, 3.0f);
      if (s > best_score) best_score = s, best = e;
    }
    if (best < 0) return false;  // disconnected, or reachable only through a bathroom
    chosen.push_back(best);
    enter(adj[std::size_t(best)].a), enter(adj[std::size_t(best)].b);
  }
  // A few loops between public rooms, as real plans have.
  int loops = 0;
  for (int e = 0; e < int(adj.size()) && loops < 2; ++e) {
    const auto& ad = adj[std::size_t(e)];
    if (ad.a > ad.b) continue;
    bool used = false;
    for (int c : chosen) {
      const auto& o = adj[std::size_t(c)];
      if ((o.a == ad.a && o.b == ad.b) || (o.a == ad.b && o.b == ad.a)) used = true;
    }
    for (const auto& [a, b] : joined) used = used || (a == ad.a && b == ad.b) || (a == ad.b && b == ad.a);
    if (used || !isPublic(types[std::size_t(ad.a)]) || !isPublic(types[std::size_t(ad.b)])) continue;
    if (rng.chance(0.5)) {
      chosen.push_back(e);
      ++loops;
    }
  }
  out.clear();
  for (int e : chosen) out.push_back(adj[std::size_t(e)]);
  return true;
}

void addRoom(FloorPlan& plan, RoomType type, const Rect& cell, int level, std::vector<int>& per_type) {
  Room r;
  r.index = int(plan.rooms.size());
  r.type = type;
  r.label = roomLabel(r.type);
  std::string base = r.label;
  std::replace(base.begin(), base.end(), ' ', '_');
  r.name = base + "_" + std::to_string(per_type[std::size_t(r.type)]++);
  r.level = level;
  r.floor_z = float(level) * plan.storeyHeight();
  r.cell = cell;
  r.interior = r.cell.shrunk(0.5f * plan.wall_thickness);
  plan.rooms.push_back(std::move(r));
}

int pushDoor(FloorPlan& plan, Door d) {
  const int k = int(plan.doors.size());
  plan.rooms[std::size_t(d.room_a)].doors.push_back(k);
  plan.rooms[std::size_t(d.room_b)].doors.push_back(k);
  plan.doors.push_back(d);
  return k;
}

// A door somewhere along the shared wall `ad` (room indices already the plan's).
void addDoor(FloorPlan& plan, const Adjacency& ad, int level, float margin, Rng& rng) {
  Door d;
  d.room_a = ad.a, d.room_b = ad.b;
  d.level = level;
  d.vertical = ad.vertical;
  d.line = ad.line;
  const float lo = ad.lo + margin + 0.5f * plan.door_width, hi = ad.hi - margin - 0.5f * plan.door_width;
  // Doors sit near a corner more often than not, which leaves whole walls for furniture.
  const double u = rng.uniform();
  const float pick = u < 0.35 ? lo : u < 0.7 ? hi : rng.uniform(lo, std::max(lo, hi));
  const float c = roundTo(pick, 0.05f);
  const float cc = std::clamp(c, lo, std::max(lo, hi));
  d.lo = cc - 0.5f * plan.door_width, d.hi = cc + 0.5f * plan.door_width;
  d.height = plan.door_height;
  pushDoor(plan, d);
}

}  // namespace plan_parts

}  // namespace emnav::scenes
