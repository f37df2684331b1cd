#include "scenes/classic_layout.h"

#include "scenes/plan_parts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace emnav::scenes {

namespace {

using namespace plan_parts;

// The classic room program: the four essentials, then rooms drawn by weight; a hallway strip
// for many rooms.
std::vector<Want> makeProgram(int n, Rng& rng) {
  auto areaOf = [&](RoomType t) { return roomArea(t, rng); };
  std::vector<RoomType> types = {RoomType::kLivingRoom, RoomType::kKitchen, RoomType::kBedroom, RoomType::kBathroom};
  // A hallway when there are many rooms to connect; it is laid out as a strip, not from an area.
  const bool hallway = n >= 8 || (n >= 6 && rng.chance(0.5));
  const int want_rooms = n - (hallway ? 1 : 0);
  std::vector<RoomTypeDraw> pool = {{RoomType::kBedroom, 3.0, 3},     {RoomType::kDiningRoom, 2.0, 1},
                                    {RoomType::kOffice, 1.5, 1},      {RoomType::kToilet, 1.2, 1},
                                    {RoomType::kLaundryRoom, 1.0, 1}, {RoomType::kCloset, 1.0, 2},
                                    {RoomType::kEntryway, 1.0, 1},    {RoomType::kBathroom, 0.6, 1}};
  drawRoomTypes(pool, want_rooms, rng, types);
  std::vector<Want> out;
  for (RoomType t : types) out.push_back({t, areaOf(t)});
  if (hallway) out.push_back({RoomType::kHallway, 0.0f});
  return out;
}

// One layout attempt; false when a rule is violated (the caller retries with new draws).
bool tryLayout(const std::vector<Want>& program, FloorPlan& plan, Rng& rng) {
  const float t = plan.wall_thickness;
  std::vector<Want> rooms = program;
  rng.shuffle(rooms);
  const bool hallway =
      std::any_of(rooms.begin(), rooms.end(), [](const Want& w) { return w.type == RoomType::kHallway; });
  float S = 0;
  for (const auto& w : rooms) S += w.area;
  const float aspect = rng.uniform(1.05f, 1.6f);
  const float hw = hallway ? roundTo(rng.uniform(1.35f, 1.7f), 0.05f) : 0.0f;
  // Long side W along x: W * D = S + hw * W with W / D = aspect.
  float W = 0.5f * (aspect * hw + std::sqrt(aspect * aspect * hw * hw + 4.0f * aspect * S));
  float D = W / aspect;
  // Keep the footprint within 60..200 m2 by scaling the rooms.
  const float A = W * D;
  const float target = std::clamp(A, 62.0f, 198.0f);
  if (A != target) {
    const float s = target / A;
    for (auto& w : rooms) w.area *= s;
    S *= s;
    W = 0.5f * (aspect * hw + std::sqrt(aspect * aspect * hw * hw + 4.0f * aspect * S));
    D = W / aspect;
  }
  W = roundTo(W, 0.1f), D = roundTo(D, 0.1f);
  plan.footprint = Rect{0, 0, W, D};

  std::vector<int> ids;
  std::vector<float> area;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    area.push_back(rooms[i].area);
    if (rooms[i].type != RoomType::kHallway) ids.push_back(int(i));
  }
  std::vector<Rect> cells(rooms.size());
  if (hallway) {
    const int hall =
        int(std::find_if(rooms.begin(), rooms.end(), [](const Want& w) { return w.type == RoomType::kHallway; }) -
            rooms.begin());
    // Two bands either side of the strip, rooms dealt to the band with less area so far.
    std::vector<int> sorted = ids;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [&](int a, int b) { return area[std::size_t(a)] > area[std::size_t(b)]; });
    std::vector<int> lower, upper;
    float al = 0, au = 0;
    for (int i : sorted) {
      const bool to_lower = al < au || (al == au && rng.chance(0.5));
      (to_lower ? lower : upper).push_back(i);
      (to_lower ? al : au) += area[std::size_t(i)];
    }
    if (lower.empty() || upper.empty()) return false;
    // Shuffled for variety, or largest first so that the small rooms end up cut from one
    // block together (a toilet next to a closet), which crowded plans need.
    const bool sorted_bands = rng.chance(0.5);
    if (!sorted_bands) {
      rng.shuffle(lower);
      rng.shuffle(upper);
    }
    const float ys = roundTo((D - hw) * al / (al + au), 0.05f);
    if (ys < 2.4f || D - hw - ys < 2.4f) return false;
    cells[std::size_t(hall)] = Rect{0, ys, W, ys + hw};
    splitRooms(lower, rooms, Rect{0, 0, W, ys}, rng, cells);
    splitRooms(upper, rooms, Rect{0, ys + hw, W, D}, rng, cells);
  } else {
    splitRooms(ids, rooms, plan.footprint, rng, cells);
  }
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const Rect& c = cells[i];
    const float mn = std::min(c.width(), c.height()), mx = std::max(c.width(), c.height());
    if (mn < minDimension(rooms[i].type)) return false;
    if (rooms[i].type != RoomType::kHallway && mx > 2.8f * mn) return false;
  }

  // Doors: Prim's spanning tree over long-enough shared walls, hubs first, leaves stay leaves.
  const float margin = 0.5f * t + 0.3f;
  const int n = int(rooms.size());
  std::vector<RoomType> types;
  for (const auto& w : rooms) types.push_back(w.type);
  std::vector<Adjacency> chosen;
  if (!chooseDoors(cells, types, plan.door_width + 2.0f * margin, rng, chosen)) return false;

  plan.rooms.clear();
  plan.doors.clear();
  std::vector<int> per_type(kRoomTypeCount, 0);
  for (int i = 0; i < n; ++i) addRoom(plan, rooms[std::size_t(i)].type, cells[std::size_t(i)], 0, per_type);
  for (const auto& ad : chosen) addDoor(plan, ad, 0, margin, rng);
  return true;
}

// Band rooms of one storey of a two-floor house: living spaces below, bedrooms above.
std::vector<Want> makeStoreyProgram(int level, int n, Rng& rng) {
  std::vector<RoomType> types;
  std::vector<RoomTypeDraw> pool;
  if (level == 0) {
    types = {RoomType::kLivingRoom, RoomType::kKitchen};
    pool = {{RoomType::kDiningRoom, 2.0, 1},  {RoomType::kToilet, 1.5, 1},   {RoomType::kOffice, 1.0, 1},
            {RoomType::kLaundryRoom, 1.0, 1}, {RoomType::kEntryway, 1.0, 1}, {RoomType::kCloset, 0.6, 1},
            {RoomType::kBedroom, 0.5, 1}};
  } else {
    types = {RoomType::kBedroom, RoomType::kBathroom};
    pool = {{RoomType::kBedroom, 3.0, 2}, {RoomType::kOffice, 1.5, 1},      {RoomType::kCloset, 1.0, 2},
            {RoomType::kToilet, 0.8, 1},  {RoomType::kLaundryRoom, 0.5, 1}, {RoomType::kBathroom, 0.6, 1}};
  }
  drawRoomTypes(pool, n, rng, types);
  types.resize(std::size_t(std::min<int>(n, int(types.size()))));
  std::vector<Want> out;
  // Small rooms at least 6 m2: a band is 3-4 m deep, so smaller ones come out too thin.
  for (RoomType t : types) out.push_back({t, std::max(6.0f, roomArea(t, rng))});
  return out;
}

// Deals rooms (largest first) to the band whose share of its target area is smallest.
void dealBands(const std::vector<Want>& rooms, float lower_target, float upper_target, Rng& rng,
               std::vector<int>& lower, std::vector<int>& upper, float& al, float& au) {
  std::vector<int> sorted(rooms.size());
  std::iota(sorted.begin(), sorted.end(), 0);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [&](int a, int b) { return rooms[std::size_t(a)].area > rooms[std::size_t(b)].area; });
  al = au = 0;
  for (int i : sorted) {
    const float fl = al / lower_target, fu = au / upper_target;
    const bool to_lower = fl < fu || (fl == fu && rng.chance(0.5));
    (to_lower ? lower : upper).push_back(i);
    (to_lower ? al : au) += rooms[std::size_t(i)].area;
  }
  // Two rooms per band at least: one room would be a strip along the whole house.
  for (int guard = 0; guard < 4; ++guard) {
    auto& few = lower.size() < upper.size() ? lower : upper;
    auto& many = lower.size() < upper.size() ? upper : lower;
    if (few.size() >= 2 || many.size() <= 2) break;
    const int smallest = many.back();  // dealt largest first
    many.pop_back();
    few.push_back(smallest);
    const float a = rooms[std::size_t(smallest)].area;
    (&few == &lower ? al : au) += a;
    (&few == &lower ? au : al) -= a;
  }
  if (rng.chance(0.5)) {
    rng.shuffle(lower);
    rng.shuffle(upper);
  }
}

constexpr float kFootLanding = 0.9f;  // clear floor between the foot door and the first riser
constexpr float kStripPart = 2.2f;    // shortest hallway beside the stairwell (room for a door)

// Two storeys over one footprint: a hallway strip along x holding the stairwell cell,
// bands of rooms below and above it on each level (see floor_plan.h).
bool tryTwoFloorLayout(std::vector<Want> prog0, std::vector<Want> prog1, FloorPlan& plan, Rng& rng) {
  const float t = plan.wall_thickness;
  rng.shuffle(prog0);
  rng.shuffle(prog1);
  float S0 = 0, S1 = 0;
  for (const auto& w : prog0) S0 += w.area;
  for (const auto& w : prog1) S1 += w.area;
  const float storey = plan.storeyHeight();
  Stair st;
  st.risers = int(std::ceil(storey / kMaxRiser - 1e-4f));
  st.riser = storey / float(st.risers);
  st.tread = kTread;
  const float run = float(st.risers - 1) * st.tread;
  const float len = std::ceil((t + kFootLanding + run) / 0.05f - 1e-3f) * 0.05f;
  const float aspect = rng.uniform(1.05f, 1.6f);
  const float hw = roundTo(rng.uniform(1.4f, 1.75f), 0.05f);
  const float S = std::clamp(std::max(S0, S1), 70.0f, 180.0f);
  float W = 0.5f * (aspect * hw + std::sqrt(aspect * aspect * hw * hw + 4.0f * aspect * S));
  W = std::max(roundTo(W, 0.1f), std::ceil((len + 2.0f * kStripPart) * 10.0f) / 10.0f);
  float D = roundTo(std::max(S / W + hw, hw + 7.2f), 0.1f);  // bands >= 3.6 m deep on average
  if (W * D > 198.0f) D = std::floor(198.0f / W * 10.0f) / 10.0f;
  if (W * D < 62.0f) D = std::ceil(62.0f / W * 10.0f) / 10.0f;
  plan.footprint = Rect{0, 0, W, D};

  // Bands: the ground program sets where the strip lies; the upper one is dealt to match.
  // Each storey gets a few deals and splits of its own before the attempt is given up.
  auto fits = [&](const std::vector<Want>& prog, const std::vector<Rect>& cells) {
    for (std::size_t i = 0; i < prog.size(); ++i) {
      const Rect& c = cells[i];
      const float mn = std::min(c.width(), c.height()), mx = std::max(c.width(), c.height());
      if (mn < minDimension(prog[i].type) || mx > 2.8f * mn) return false;
    }
    return true;
  };
  float ys = -1;
  std::vector<Rect> cells0(prog0.size()), cells1(prog1.size());
  for (int k = 0; k < 20 && ys < 0; ++k) {
    std::vector<int> low, up;
    float al = 0, au = 0;
    dealBands(prog0, 1.0f, 1.0f, rng, low, up, al, au);
    if (low.empty() || up.empty()) continue;
    const float y = roundTo((D - hw) * al / (al + au), 0.05f);
    if (y < 2.4f || D - hw - y < 2.4f) continue;
    splitRooms(low, prog0, Rect{0, 0, W, y}, rng, cells0);
    splitRooms(up, prog0, Rect{0, y + hw, W, D}, rng, cells0);
    if (fits(prog0, cells0)) ys = y;
  }
  if (ys < 0) return false;
  bool upper_ok = false;
  for (int k = 0; k < 20 && !upper_ok; ++k) {
    std::vector<int> low, up;
    float al = 0, au = 0;
    dealBands(prog1, ys, D - hw - ys, rng, low, up, al, au);
    if (low.empty() || up.empty()) continue;
    splitRooms(low, prog1, Rect{0, 0, W, ys}, rng, cells1);
    splitRooms(up, prog1, Rect{0, ys + hw, W, D}, rng, cells1);
    upper_ok = fits(prog1, cells1);
  }
  if (!upper_ok) return false;
  // The strip: hallway | stairwell | hallway.
  const float xs = roundTo(rng.uniform(kStripPart, W - len - kStripPart), 0.05f);
  st.dir = rng.chance(0.5) ? 1 : -1;
  const Rect hall_l{0, ys, xs, ys + hw}, well{xs, ys, xs + len, ys + hw}, hall_r{xs + len, ys, W, ys + hw};

  // Doors per level over that level's cells (the stairwell's doors are fixed below).
  const float margin = 0.5f * t + 0.3f;
  std::vector<Rect> c0 = cells0, c1 = cells1;
  std::vector<RoomType> t0, t1;
  for (const auto& w : prog0) t0.push_back(w.type);
  for (const auto& w : prog1) t1.push_back(w.type);
  for (auto* c : {&c0, &c1}) c->insert(c->end(), {hall_l, hall_r});
  for (auto* v : {&t0, &t1}) v->insert(v->end(), {RoomType::kHallway, RoomType::kHallway});
  std::vector<Adjacency> d0, d1;
  if (!chooseDoors(c0, t0, plan.door_width + 2.0f * margin, rng, d0)) return false;
  if (!chooseDoors(c1, t1, plan.door_width + 2.0f * margin, rng, d1)) return false;

  plan.rooms.clear();
  plan.doors.clear();
  plan.levels = 2;
  std::vector<int> per_type(kRoomTypeCount, 0);
  for (std::size_t i = 0; i < c0.size(); ++i) addRoom(plan, t0[i], c0[i], 0, per_type);
  st.room = int(plan.rooms.size());
  addRoom(plan, RoomType::kStairs, well, 0, per_type);
  const int base1 = int(plan.rooms.size());
  for (std::size_t i = 0; i < c1.size(); ++i) addRoom(plan, t1[i], c1[i], 1, per_type);
  for (auto ad : d0) addDoor(plan, ad, 0, margin, rng);
  for (auto ad : d1) {
    ad.a += base1, ad.b += base1;
    addDoor(plan, ad, 1, margin, rng);
  }
  // Hallway indices: the strip parts follow the band rooms on each level.
  const int l0 = int(prog0.size()), r0 = l0 + 1, l1 = base1 + int(prog1.size()), r1 = l1 + 1;
  auto stripDoor = [&](int a, int b, float line, int level) {
    Door d;
    d.room_a = a, d.room_b = b, d.level = level, d.vertical = true, d.line = line;
    const float c = ys + 0.5f * hw;
    d.lo = c - 0.5f * plan.door_width, d.hi = c + 0.5f * plan.door_width;
    d.height = plan.door_height;
    return pushDoor(plan, d);
  };
  const Rect in = well.shrunk(0.5f * t);
  const float landing = in.width() - run;
  if (st.dir > 0) {
    st.foot_room = l0, st.top_room = r1;
    st.foot_door = stripDoor(l0, st.room, xs, 0);
    st.top_door = stripDoor(st.room, r1, xs + len, 1);
    st.first_riser = in.x0 + landing;
  } else {
    st.foot_room = r0, st.top_room = l1;
    st.foot_door = stripDoor(st.room, r0, xs + len, 0);
    st.top_door = stripDoor(l1, st.room, xs, 1);
    st.first_riser = in.x1 - landing;
  }
  st.y0 = in.y0 + 0.002f, st.y1 = in.y1 - 0.002f;
  st.width = st.y1 - st.y0;
  st.z0 = 0, st.z1 = storey;
  st.opening = well;
  plan.stairs = {st};
  return true;
}

}  // namespace

FloorPlan generateClassicLayout(const FloorPlanParams& p, Rng& rng) {
  FloorPlan plan;
  plan.wall_height = roundTo(rng.uniform(2.6f, 3.0f), 0.05f);
  plan.wall_thickness = roundTo(rng.uniform(0.10f, 0.20f), 0.01f);
  plan.door_width = 1.0f;
  plan.door_height = roundTo(rng.uniform(2.0f, 2.1f), 0.01f);
  int n = rng.uniformInt(std::max(p.min_rooms, 4), p.max_rooms);
  if (p.max_rooms < 4) n = p.max_rooms;
  if (p.floors == 2) {
    // Per storey: the rooms beside the strip (4..7, two per band at least: a storey is about
    // 10 m long beside a stair); the strip adds two hallways on each level and the stairs below.
    const int n0 = std::clamp(n, 4, 7),
              n1 = std::clamp(rng.uniformInt(std::max(p.min_rooms, 4), std::max(p.max_rooms, 4)), 4, 7);
    for (int attempt = 0;; ++attempt) {
      const int shrink = attempt / 1000;
      Rng sub = rng.fork(std::uint64_t(attempt));
      auto prog0 = makeStoreyProgram(0, std::max(4, n0 - shrink), sub);
      auto prog1 = makeStoreyProgram(1, std::max(4, n1 - shrink), sub);
      if (tryTwoFloorLayout(prog0, prog1, plan, sub)) {
        plan.attempts = attempt + 1;
        return plan;
      }
    }
  }
  for (int attempt = 0;; ++attempt) {
    // After many failures the program gets a new draw (and every 1000, one room fewer):
    // a plan always comes out, deterministically.
    const int rooms = std::max(1, n - attempt / 1000);
    Rng sub = rng.fork(std::uint64_t(attempt));
    std::vector<Want> program = makeProgram(rooms, sub);
    if (rooms < 4) program.resize(std::size_t(rooms));
    if (tryLayout(program, plan, sub)) {
      plan.attempts = attempt + 1;
      return plan;
    }
  }
}

}  // namespace emnav::scenes
