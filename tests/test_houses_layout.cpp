// Generated houses, 200 seeds: every room reachable by the agent (a flood fill on a 5 cm
// occupancy grid with the agent's 0.25 m radius, obstacles = walls and furniture footprints
// from the built triangles), furniture not overlapping, doors not blocked, every room
// labelled with a polygon that matches its floor triangles, and the plan rules. Two-floor
// houses, 50 seeds: every room on both floors reachable over the stair (a flood fill across
// the storeys' grids whose heights come from the stair's triangles and change by at most a
// riser), the stair's risers, treads, width, stairwell opening and side walls measured on
// the mesh, regions with levels, and furniture on its storey.
#include "assets/core/error.h"
#include "scenes/house_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>

using namespace emnav;
using scenes::Rect;

namespace {

constexpr float kCell = scenes::kGridCell;
constexpr float kAgentRadius = 0.25f;

bool isStructure(const std::string& cat) {
  return cat == "floor" || cat == "wall" || cat == "ceiling" || cat == "door";
}

// Plan rectangle of an object's built triangles.
Rect planBounds(const assets::Object& o) {
  return {o.bounds.min.x(), o.bounds.min.y(), o.bounds.max.x(), o.bounds.max.y()};
}

// A grid over the whole footprint (the scenes' RoomGrid layout: cell centres at world
// multiples of kCell) with the cells reached by a flood fill.
struct HouseGrid : scenes::RoomGrid {
  std::vector<std::uint8_t> reached;
  bool reachedAt(float x, float y) const {
    int i, j;
    return cellOf({x, y}, i, j) && reached[std::size_t(j) * nx + i];
  }
  // Marks not free every cell whose centre lies within the agent's radius of cell (i, j).
  void blockAround(int i, int j) {
    const int rad = int(std::ceil(kAgentRadius / kCell));
    for (int dj = -rad; dj <= rad; ++dj)
      for (int di = -rad; di <= rad; ++di) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        if (float(di * di + dj * dj) * kCell * kCell < kAgentRadius * kAgentRadius) free[std::size_t(b) * nx + a] = 0;
      }
  }
};

// Open space = room interiors and door openings; blocked = the rest and furniture (rugs
// excepted). A cell is free when no blocked cell centre lies within the agent's radius.
HouseGrid floodHouse(const scenes::House& h) {
  const auto& plan = h.plan;
  HouseGrid g;
  const Rect fp = plan.footprint;
  g.x0 = std::floor(fp.x0 / kCell) * kCell, g.y0 = std::floor(fp.y0 / kCell) * kCell;
  g.nx = int(std::ceil((fp.x1 - g.x0) / kCell)) + 1, g.ny = int(std::ceil((fp.y1 - g.y0) / kCell)) + 1;
  const std::size_t n = std::size_t(g.nx) * g.ny;
  std::vector<std::uint8_t> blocked(n, 1);
  std::vector<Rect> open, obstacles;
  for (const auto& r : plan.rooms) open.push_back(r.interior);
  for (const auto& d : plan.doors) open.push_back(d.opening(plan.wall_thickness));
  for (const auto& o : h.scene.objects) {
    const std::string& cat = h.scene.categories[std::size_t(o.category)];
    if (!isStructure(cat) && cat != "rug") obstacles.push_back(planBounds(o));
  }
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const scenes::Vec2 p(g.x0 + i * kCell, g.y0 + j * kCell);
      bool in = false;
      for (const Rect& r : open) in = in || r.contains(p);
      bool obs = false;
      for (const Rect& r : obstacles) obs = obs || r.contains(p);
      blocked[std::size_t(j) * g.nx + i] = !in || obs;
    }
  g.free.assign(n, 1);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (!blocked[std::size_t(j) * g.nx + i]) continue;
      g.free[std::size_t(j) * g.nx + i] = 0;
      // Only blocked cells next to open ones can be the nearest obstacle of a free cell.
      bool edge = false;
      for (int k = 0; k < 4 && !edge; ++k) {
        const int a = i + (k == 0) - (k == 1), b = j + (k == 2) - (k == 3);
        edge = a >= 0 && b >= 0 && a < g.nx && b < g.ny && !blocked[std::size_t(b) * g.nx + a];
      }
      if (edge) g.blockAround(i, j);
    }
  // Reached from the first room's view (nothing when its cell is blocked).
  const auto& v0 = h.views.at(0).position;
  g.reached = scenes::floodFrom(g, {v0.x(), v0.y()});
  if (g.reached.empty()) g.reached.assign(n, 0);
  return g;
}

float triArea(const assets::Scene& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return 0.5f * (s.positions[tri[1]] - s.positions[tri[0]]).cross(s.positions[tri[2]] - s.positions[tri[0]]).norm();
}

const std::vector<std::string>& allowedLabels() {
  static const std::vector<std::string> v = {"living room", "kitchen", "dining room",  "bedroom", "bathroom", "toilet",
                                             "office",      "hallway", "laundry room", "closet",  "entryway", "stairs"};
  return v;
}

// `count` houses seeded from (seed, i), without colours (those are tested in test_houses_output).
std::vector<scenes::House>* generateHouses(std::uint64_t seed, int count, int floors) {
  auto* houses = new std::vector<scenes::House>();
  for (int i = 0; i < count; ++i) {
    scenes::HouseParams p;
    p.seed = scenes::houseSeed(seed, i);
    p.plan.floors = floors;
    p.render_colors = false;
    houses->push_back(scenes::generateHouse(p));
  }
  return houses;
}

// A suite sharing `Count` houses of `Floors` floors seeded from `Seed`, generated once.
template <std::uint64_t Seed, int Count, int Floors>
class GeneratedHouses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { houses_ = generateHouses(Seed, Count, Floors); }
  static void TearDownTestSuite() {
    delete houses_;
    houses_ = nullptr;
  }
  static std::vector<scenes::House>* houses_;
};
template <std::uint64_t Seed, int Count, int Floors>
std::vector<scenes::House>* GeneratedHouses<Seed, Count, Floors>::houses_ = nullptr;

using Houses = GeneratedHouses<12345, 200, 1>;
using TwoFloorHouses = GeneratedHouses<2024, 50, 2>;

}  // namespace

TEST_F(Houses, EveryRoomIsReachableFromEveryOther) {
  for (const auto& h : *houses_) {
    const HouseGrid g = floodHouse(h);
    for (const auto& r : h.plan.rooms) {
      const auto& v = h.views[std::size_t(r.index)].position;
      EXPECT_TRUE(g.reachedAt(v.x(), v.y())) << "seed " << h.params.seed << ": " << r.name << " not reachable";
      // The view point is inside its room, at eye height.
      EXPECT_TRUE(r.interior.contains({v.x(), v.y()})) << "seed " << h.params.seed << " " << r.name;
      EXPECT_NEAR(v.z(), r.floor_z + scenes::kCameraHeight, 1e-5f);
    }
    for (const auto& d : h.plan.doors)
      EXPECT_TRUE(g.reachedAt(d.center().x(), d.center().y()))
          << "seed " << h.params.seed << ": door between " << h.plan.rooms[std::size_t(d.room_a)].name << " and "
          << h.plan.rooms[std::size_t(d.room_b)].name << " not passable";
  }
}

TEST_F(Houses, DoorsFormAConnectedGraphWithLeafRoomsAsLeaves) {
  for (const auto& h : *houses_) {
    const int n = int(h.plan.rooms.size());
    std::vector<int> comp(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) comp[std::size_t(i)] = i;
    std::function<int(int)> find = [&](int x) {
      return comp[std::size_t(x)] == x ? x : comp[std::size_t(x)] = find(comp[std::size_t(x)]);
    };
    for (const auto& d : h.plan.doors) comp[std::size_t(find(d.room_a))] = find(d.room_b);
    std::set<int> roots;
    for (int i = 0; i < n; ++i) roots.insert(find(i));
    EXPECT_EQ(roots.size(), 1u) << "seed " << h.params.seed;
    EXPECT_GE(int(h.plan.doors.size()), n - 1);
    for (const auto& r : h.plan.rooms)
      if (scenes::isLeafRoom(r.type)) EXPECT_EQ(r.doors.size(), 1u) << "seed " << h.params.seed << " " << r.name;
  }
}

TEST_F(Houses, FurnitureDoesNotOverlapAndStaysInItsFootprint) {
  int pairs_checked = 0;
  for (const auto& h : *houses_) {
    const auto& s = h.scene;
    for (std::size_t i = 0; i < h.furniture.size(); ++i) {
      const auto& it = h.furniture[i];
      const auto& o = s.objects[std::size_t(h.furniture_object[i] - 1)];
      const Rect b = planBounds(o);
      const Rect& f = it.footprint;
      EXPECT_TRUE(b.x0 >= f.x0 - 1e-3f && b.y0 >= f.y0 - 1e-3f && b.x1 <= f.x1 + 1e-3f && b.y1 <= f.y1 + 1e-3f)
          << "seed " << h.params.seed << ": " << o.name << " sticks out of its footprint";
      const Rect in = h.plan.rooms[std::size_t(it.room)].interior;
      EXPECT_TRUE(b.x0 >= in.x0 - 1e-3f && b.y0 >= in.y0 - 1e-3f && b.x1 <= in.x1 + 1e-3f && b.y1 <= in.y1 + 1e-3f)
          << "seed " << h.params.seed << ": " << o.name << " is in a wall";
    }
    for (std::size_t i = 0; i < h.furniture.size(); ++i)
      for (std::size_t j = i + 1; j < h.furniture.size(); ++j) {
        if (h.furniture[i].category == "rug" || h.furniture[j].category == "rug") continue;  // rugs lie under things
        const auto& a = s.objects[std::size_t(h.furniture_object[i] - 1)].bounds;
        const auto& b = s.objects[std::size_t(h.furniture_object[j] - 1)].bounds;
        const assets::Vec3 pen = a.max.cwiseMin(b.max) - a.min.cwiseMax(b.min);
        ++pairs_checked;
        EXPECT_FALSE(pen.x() > 5e-3f && pen.y() > 5e-3f && pen.z() > 5e-3f)
            << "seed " << h.params.seed << ": " << s.objects[std::size_t(h.furniture_object[i] - 1)].name
            << " overlaps " << s.objects[std::size_t(h.furniture_object[j] - 1)].name;
      }
  }
  EXPECT_GT(pairs_checked, 10000);
}

TEST_F(Houses, NoDoorIsBlocked) {
  for (const auto& h : *houses_) {
    const float t = h.plan.wall_thickness;
    for (const auto& d : h.plan.doors) {
      for (int room : {d.room_a, d.room_b}) {
        const Rect zone = d.clearZone(room, t, 1.0f, 0.1f);
        for (std::size_t i = 0; i < h.furniture.size(); ++i) {
          if (h.furniture[i].category == "rug") continue;
          const auto& o = h.scene.objects[std::size_t(h.furniture_object[i] - 1)];
          EXPECT_FALSE(zone.overlaps(planBounds(o), 1e-3f))
              << "seed " << h.params.seed << ": " << o.name << " stands in front of a door of "
              << h.plan.rooms[std::size_t(room)].name;
        }
      }
    }
  }
}

TEST_F(Houses, EveryRoomHasALabelAndAPolygonMatchingItsFloor) {
  for (const auto& h : *houses_) {
    const auto& s = h.scene;
    ASSERT_EQ(s.regions.size(), h.plan.rooms.size());
    std::vector<double> floor_area(s.regions.size(), 0.0);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      if (s.categories[std::size_t(s.categoryOfTriangle(t))] != "floor") continue;
      const int r = s.triangle_region[t];
      ASSERT_GE(r, 0);
      floor_area[std::size_t(r)] += triArea(s, t);
      const auto& tri = s.triangles[t];
      const assets::Vec3 c = (s.positions[tri[0]] + s.positions[tri[1]] + s.positions[tri[2]]) / 3.0f;
      EXPECT_TRUE(s.regions[std::size_t(r)].contains(assets::Vec2(c.x(), c.y())));
      EXPECT_NEAR(c.z(), s.regions[std::size_t(r)].floor_z, 1e-5f);
    }
    std::set<std::string> names;
    double total = 0;
    for (const auto& r : s.regions) {
      EXPECT_NE(std::find(allowedLabels().begin(), allowedLabels().end(), r.label), allowedLabels().end()) << r.label;
      EXPECT_TRUE(names.insert(r.name).second) << "duplicate region name " << r.name;
      EXPECT_GE(r.polygon.size(), 3u);
      EXPECT_GT(r.area(), 1.0f);
      EXPECT_NEAR(floor_area[std::size_t(r.id)], r.area(), 1e-4 * r.area())
          << "seed " << h.params.seed << " " << r.name;
      total += r.area();
    }
    // The rooms tile the footprint.
    EXPECT_NEAR(total, h.plan.footprint.area(), 1e-3 * total);
  }
}

TEST_F(Houses, PlanRulesHold) {
  std::set<std::string> categories, labels;
  for (const auto& h : *houses_) {
    const auto& p = h.plan;
    EXPECT_GE(p.rooms.size(), 5u);
    EXPECT_LE(p.rooms.size(), 12u);
    EXPECT_GE(p.footprint.area(), 60.0f);
    EXPECT_LE(p.footprint.area(), 200.0f);
    EXPECT_GE(p.wall_height, 2.6f - 1e-4f);
    EXPECT_LE(p.wall_height, 3.0f + 1e-4f);
    EXPECT_GE(p.wall_thickness, 0.1f - 1e-4f);
    EXPECT_LE(p.wall_thickness, 0.2f + 1e-4f);
    for (const auto& d : p.doors) {
      EXPECT_GE(d.hi - d.lo, 0.9f);
      EXPECT_GE(d.height, 2.0f - 1e-4f);
      EXPECT_LE(d.height, 2.1f + 1e-4f);
    }
    for (const auto& r : p.rooms) labels.insert(r.label);
    for (const auto& it : h.furniture) categories.insert(it.category);
    // Every furniture object has a colour name; kitchens have a fridge, bedrooms a bed.
    for (std::size_t i = 0; i < h.furniture.size(); ++i)
      EXPECT_FALSE(h.object_color[std::size_t(h.furniture_object[i] - 1)].empty());
    for (const auto& r : p.rooms) {
      std::set<std::string> in;
      for (const auto& it : h.furniture)
        if (it.room == r.index) in.insert(it.category);
      if (r.type == scenes::RoomType::kKitchen)
        EXPECT_TRUE(in.count("fridge") && in.count("stove")) << "seed " << h.params.seed;
      if (r.type == scenes::RoomType::kBedroom) EXPECT_TRUE(in.count("bed")) << "seed " << h.params.seed;
      if (r.type == scenes::RoomType::kBathroom || r.type == scenes::RoomType::kToilet)
        EXPECT_TRUE(in.count("toilet")) << "seed " << h.params.seed << " " << r.name;
      if (r.type == scenes::RoomType::kLivingRoom) EXPECT_TRUE(in.count("sofa")) << "seed " << h.params.seed;
    }
  }
  EXPECT_GE(categories.size(), 25u);
  EXPECT_EQ(labels.size(), 11u);  // all room types but stairs (single floor)
  EXPECT_EQ(scenes::furnitureCategories().size(), 34u);
  for (const auto& c : categories)
    EXPECT_NE(std::find(scenes::furnitureCategories().begin(), scenes::furnitureCategories().end(), c),
              scenes::furnitureCategories().end())
        << c;
}

TEST(HouseParams, RoomCountFollowsTheOptions) {
  for (int n : {5, 8, 12})
    for (int i = 0; i < 5; ++i) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(7, i);
      p.plan.min_rooms = p.plan.max_rooms = n;
      const auto h = scenes::generateHouse(p);
      EXPECT_EQ(int(h.plan.rooms.size()), n) << "seed " << p.seed;
    }
  scenes::HouseParams bad;
  bad.plan.min_rooms = 9, bad.plan.max_rooms = 6;
  EXPECT_THROW(scenes::generateHouse(bad), Error);
  bad.plan.min_rooms = 5, bad.plan.max_rooms = 13;
  EXPECT_THROW(scenes::generateHouse(bad), Error);
}

// ---- Two floors ------------------------------------------------------------------------

namespace {

bool upward(const assets::Scene& s, std::size_t t) { return s.faceNormal(t).z() > 0.9f; }

bool inTriangle2d(const assets::Scene& s, std::size_t t, float x, float y) {
  const auto& tri = s.triangles[t];
  const assets::Vec3 &a = s.positions[tri[0]], &b = s.positions[tri[1]], &c = s.positions[tri[2]];
  auto side = [&](const assets::Vec3& p, const assets::Vec3& q) {
    return (q.x() - p.x()) * (y - p.y()) - (q.y() - p.y()) * (x - p.x());
  };
  const float d1 = side(a, b), d2 = side(b, c), d3 = side(c, a);
  const bool neg = d1 < 0 || d2 < 0 || d3<0, pos = d1> 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

// Triangles of the built stair (category "stairs").
std::vector<std::size_t> stairTriangles(const assets::Scene& s) {
  std::vector<std::size_t> out;
  const int cat = s.categoryId("stairs");
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
    if (cat > 0 && s.categoryOfTriangle(t) == cat) out.push_back(t);
  return out;
}

// Walking height over the stairwell from the built triangles: the lowest upward stair face
// under (x, y) (the tread; the handrail lies above it), the floor when there is none.
float stairHeight(const assets::Scene& s, const std::vector<std::size_t>& tris, float x, float y, float floor_z) {
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t t : tris) {
    if (!upward(s, t) || !inTriangle2d(s, t, x, y)) continue;
    best = std::min(best, s.positions[s.triangles[t][0]].z());
  }
  return std::isfinite(best) ? best : floor_z;
}

// Flood fill over both storeys: one 5 cm grid per level (open = that level's room
// interiors and door openings, plus the stairwell on both; blocked = the rest and that
// level's furniture, dilated by the agent's radius), each cell with a walking height (the
// level's floor, or the stair's tread from the triangles). Neighbouring free cells are
// joined when their heights differ by at most a riser (0.19 m); a stairwell cell is the
// same place on both grids. `flat_stairs` pretends the treads are missing (control).
struct StoreyFlood {
  HouseGrid g[2];
  std::vector<float> height[2];
  bool reachedAt(int level, float x, float y) const { return g[level].reachedAt(x, y); }
};

StoreyFlood floodStoreys(const scenes::House& h, bool flat_stairs = false) {
  const auto& plan = h.plan;
  const auto& s = h.scene;
  StoreyFlood f;
  const auto tris = stairTriangles(s);
  const Rect fp = plan.footprint;
  for (int level = 0; level < 2; ++level) {
    HouseGrid& g = f.g[level];
    g.x0 = std::floor(fp.x0 / kCell) * kCell, g.y0 = std::floor(fp.y0 / kCell) * kCell;
    g.nx = int(std::ceil((fp.x1 - g.x0) / kCell)) + 1, g.ny = int(std::ceil((fp.y1 - g.y0) / kCell)) + 1;
    const std::size_t n = std::size_t(g.nx) * g.ny;
    std::vector<Rect> open, obstacles, well;
    for (const auto& r : plan.rooms) {
      if (r.type == scenes::RoomType::kStairs) well.push_back(r.interior);
      if (r.level == level || r.type == scenes::RoomType::kStairs) open.push_back(r.interior);
    }
    for (const auto& d : plan.doors)
      if (d.level == level) open.push_back(d.opening(plan.wall_thickness));
    for (std::size_t i = 0; i < h.furniture.size(); ++i)
      if (h.furniture[i].category != "rug" && plan.rooms[std::size_t(h.furniture[i].room)].level == level)
        obstacles.push_back(planBounds(s.objects[std::size_t(h.furniture_object[i] - 1)]));
    std::vector<std::uint8_t> blocked(n, 1);
    f.height[level].assign(n, float(level) * plan.storeyHeight());
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const scenes::Vec2 p(g.x0 + i * kCell, g.y0 + j * kCell);
        bool in = false, in_well = false, obs = false;
        for (const Rect& r : open) in = in || r.contains(p);
        for (const Rect& r : well) in_well = in_well || r.contains(p);
        for (const Rect& r : obstacles) obs = obs || r.contains(p);
        blocked[std::size_t(j) * g.nx + i] = !in || obs;
        if (in_well)
          f.height[level][std::size_t(j) * g.nx + i] = flat_stairs ? 0.0f : stairHeight(s, tris, p.x(), p.y(), 0.0f);
      }
    g.free.assign(n, 1);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (blocked[std::size_t(j) * g.nx + i]) g.blockAround(i, j);
      }
    g.reached.assign(n, 0);
  }
  // Flood from the first ground-floor room's view.
  const auto& v0 = h.views.at(0).position;
  int si, sj;
  HouseGrid& g0 = f.g[0];
  if (!g0.cellOf({v0.x(), v0.y()}, si, sj) || !g0.free[std::size_t(sj) * g0.nx + si]) return f;
  const int nx = g0.nx, ny = g0.ny;
  std::vector<std::pair<int, int>> stack{{0, sj * nx + si}};
  g0.reached[std::size_t(sj * nx + si)] = 1;
  auto visit = [&](int level, int c, float from_z) {
    HouseGrid& g = f.g[level];
    if (!g.free[std::size_t(c)] || g.reached[std::size_t(c)]) return;
    if (std::abs(f.height[level][std::size_t(c)] - from_z) > 0.19f + 1e-3f) return;
    g.reached[std::size_t(c)] = 1;
    stack.push_back({level, c});
  };
  while (!stack.empty()) {
    const auto [level, c] = stack.back();
    stack.pop_back();
    const float z = f.height[level][std::size_t(c)];
    const int i = c % nx, j = c / nx;
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k)
      if (ni[k] >= 0 && nj[k] >= 0 && ni[k] < nx && nj[k] < ny) visit(level, nj[k] * nx + ni[k], z);
    visit(1 - level, c, z);  // the same cell on the other storey (only the stairwell is open on both)
  }
  return f;
}

}  // namespace

TEST_F(TwoFloorHouses, EveryRoomOnBothFloorsIsReachableOverTheStairs) {
  int upper_rooms = 0;
  for (const auto& h : *houses_) {
    ASSERT_EQ(h.plan.levels, 2);
    const StoreyFlood f = floodStoreys(h);
    const StoreyFlood flat = floodStoreys(h, /*flat_stairs=*/true);
    for (const auto& r : h.plan.rooms) {
      const auto& v = h.views[std::size_t(r.index)].position;
      EXPECT_TRUE(f.reachedAt(r.level, v.x(), v.y())) << "seed " << h.params.seed << ": " << r.name << " not reachable";
      EXPECT_NEAR(v.z(), r.floor_z + scenes::kCameraHeight, 1e-5f);
      // Without the treads the upper floor is out of reach (the test can fail).
      if (r.level == 1) {
        ++upper_rooms;
        EXPECT_FALSE(flat.reachedAt(1, v.x(), v.y())) << "seed " << h.params.seed << " " << r.name;
      }
    }
    for (const auto& d : h.plan.doors)
      EXPECT_TRUE(f.reachedAt(d.level, d.center().x(), d.center().y()))
          << "seed " << h.params.seed << ": door between " << h.plan.rooms[std::size_t(d.room_a)].name << " and "
          << h.plan.rooms[std::size_t(d.room_b)].name << " (level " << d.level << ") not passable";
  }
  EXPECT_GT(upper_rooms, 50 * 5);
}

TEST_F(TwoFloorHouses, StairHasCodeDimensionsFromItsTriangles) {
  for (const auto& h : *houses_) {
    const auto& s = h.scene;
    const auto& plan = h.plan;
    ASSERT_EQ(plan.stairs.size(), 1u);
    const auto& st = plan.stairs[0];
    EXPECT_LE(st.riser, 0.19f);
    EXPECT_GE(st.tread, 0.26f);
    EXPECT_GE(st.width, 1.0f);
    EXPECT_NEAR(st.z1 - st.z0, plan.storeyHeight(), 1e-4f);
    // Treads measured on the mesh: wide upward stair faces, grouped by height.
    std::map<int, Rect> treads;  // height in mm -> plan extent
    for (std::size_t t : stairTriangles(s)) {
      if (!upward(s, t)) continue;
      Rect r{1e9f, 1e9f, -1e9f, -1e9f};
      for (int k = 0; k < 3; ++k) {
        const auto& p = s.positions[s.triangles[t][k]];
        r.x0 = std::min(r.x0, p.x()), r.y0 = std::min(r.y0, p.y()), r.x1 = std::max(r.x1, p.x()),
        r.y1 = std::max(r.y1, p.y());
      }
      if (r.height() < 0.5f) continue;  // the handrail
      const int zmm = int(std::lround(s.positions[s.triangles[t][0]].z() * 1000));
      auto [it, fresh] = treads.emplace(zmm, r);
      if (!fresh)
        it->second = {std::min(it->second.x0, r.x0), std::min(it->second.y0, r.y0), std::max(it->second.x1, r.x1),
                      std::max(it->second.y1, r.y1)};
    }
    // Every riser (floor -> first tread -> ... -> top threshold) is at most 0.19 m.
    ASSERT_GE(treads.size(), 14u) << "seed " << h.params.seed;
    int prev = int(std::lround(st.z0 * 1000));
    for (const auto& [zmm, r] : treads) {
      EXPECT_LE(zmm - prev, 190) << "seed " << h.params.seed;
      EXPECT_GT(zmm - prev, 100) << "seed " << h.params.seed;
      prev = zmm;
      if (zmm == int(std::lround(st.z1 * 1000))) continue;  // the threshold under the top door
      EXPECT_GE(r.width(), 0.26f - 1e-3f) << "seed " << h.params.seed << " tread at " << zmm << " mm";
      EXPECT_GE(r.height(), 1.0f) << "seed " << h.params.seed;
    }
    EXPECT_EQ(prev, int(std::lround(st.z1 * 1000)));
    EXPECT_EQ(int(treads.size()), st.risers);
    // The stairwell opening: above each tread the next surface is the upper storey's
    // ceiling (no slab), and walls close both long sides from floor to that ceiling.
    const Rect run = st.run();
    const float yc = 0.5f * (st.y0 + st.y1);
    for (float x = run.x0 + 0.1f; x < run.x1; x += 0.5f) {
      const float z = stairHeight(s, stairTriangles(s), x, yc, 0.0f);
      float above = std::numeric_limits<float>::infinity();
      for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const float tz = s.positions[s.triangles[t][0]].z();
        if (s.faceNormal(t).z() < -0.9f && tz > z + 0.01f && inTriangle2d(s, t, x, yc)) above = std::min(above, tz);
      }
      EXPECT_NEAR(above, plan.storeyHeight() + plan.wall_height, 1e-3f) << "seed " << h.params.seed << " x " << x;
    }
    const auto& well = plan.rooms[std::size_t(st.room)];
    EXPECT_EQ(well.type, scenes::RoomType::kStairs);
    const float top = plan.storeyHeight() + plan.wall_height;
    for (float side : {well.interior.y0, well.interior.y1}) {
      double area = 0;  // wall faces on this side over the run
      for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const auto& tri = s.triangles[t];
        const auto &a = s.positions[tri[0]], &b = s.positions[tri[1]], &c = s.positions[tri[2]];
        if (std::abs(a.y() - side) > 1e-4f || std::abs(b.y() - side) > 1e-4f || std::abs(c.y() - side) > 1e-4f)
          continue;
        const float x0 = std::max(run.x0, std::min({a.x(), b.x(), c.x()})),
                    x1 = std::min(run.x1, std::max({a.x(), b.x(), c.x()}));
        if (x1 > x0)
          area += triArea(s, t) * (x1 - x0) /
                  std::max(1e-6f, std::max({a.x(), b.x(), c.x()}) - std::min({a.x(), b.x(), c.x()}));
      }
      EXPECT_NEAR(area, run.width() * top, 0.02 * run.width() * top)
          << "seed " << h.params.seed << " wall at y " << side;
    }
  }
}

TEST_F(TwoFloorHouses, RegionsCarryLevelsAndTileEachStorey) {
  for (const auto& h : *houses_) {
    const auto& s = h.scene;
    double area[2] = {0, 0};
    int stairs = 0;
    std::set<std::string> names;
    for (const auto& r : s.regions) {
      ASSERT_TRUE(r.level == 0 || r.level == 1);
      EXPECT_NEAR(r.floor_z, float(r.level) * h.plan.storeyHeight(), 1e-5f);
      EXPECT_TRUE(names.insert(r.name).second) << r.name;
      area[r.level] += r.area();
      if (r.label == "stairs") {
        ++stairs;
        EXPECT_EQ(r.level, 0);
        EXPECT_NEAR(r.height, h.plan.storeyHeight() + h.plan.wall_height, 1e-5f);  // through both storeys
      }
    }
    EXPECT_EQ(stairs, 1);
    const double fp = h.plan.footprint.area(), well = h.plan.stairs[0].opening.area();
    EXPECT_NEAR(area[0], fp, 1e-3 * fp);
    EXPECT_NEAR(area[1] + well, fp, 1e-3 * fp);  // the upper storey minus the stairwell
    // A point on the middle tread is in the stairs region; a point over an upper room at
    // the upper floor height is in that room, not in the room below.
    const auto& st = h.plan.stairs[0];
    const Rect run = st.run();
    const float xm = 0.5f * (run.x0 + run.x1), ym = 0.5f * (st.y0 + st.y1);
    EXPECT_EQ(s.regionAt({xm, ym, st.heightAt(xm) + 0.05f}), st.room);
    for (const auto& r : h.plan.rooms) {
      const auto c = r.interior.center();
      EXPECT_EQ(s.regionAt({c.x(), c.y(), r.floor_z + 0.05f}), r.index) << r.name;
    }
    // Both storeys have rooms: bedrooms above.
    int upper_bedrooms = 0;
    for (const auto& r : h.plan.rooms) upper_bedrooms += r.level == 1 && r.type == scenes::RoomType::kBedroom;
    EXPECT_GE(upper_bedrooms, 1);
  }
}

TEST_F(TwoFloorHouses, FurnitureClearsDoorsOnBothStoreys) {
  for (const auto& h : *houses_) {
    const float t = h.plan.wall_thickness;
    for (const auto& d : h.plan.doors)
      for (int room : {d.room_a, d.room_b}) {
        const Rect zone = d.clearZone(room, t, 1.0f, 0.1f);
        for (std::size_t i = 0; i < h.furniture.size(); ++i) {
          const auto& it = h.furniture[i];
          if (it.category == "rug" || h.plan.rooms[std::size_t(it.room)].level != d.level) continue;
          EXPECT_FALSE(zone.overlaps(it.footprint, 1e-3f))
              << "seed " << h.params.seed << ": " << it.category << " in front of a door";
        }
      }
    for (std::size_t i = 0; i < h.furniture.size(); ++i) {
      const auto& it = h.furniture[i];
      const auto& room = h.plan.rooms[std::size_t(it.room)];
      EXPECT_GE(it.z0, room.floor_z - 1e-4f) << it.category;  // on its own storey (paintings hang higher)
      EXPECT_LE(it.top(), room.floor_z + h.plan.wall_height + 1e-4f) << it.category;
      EXPECT_NE(h.plan.rooms[std::size_t(it.room)].type, scenes::RoomType::kStairs);
    }
  }
}

TEST_F(Houses, FurnitureLeavesNoPocketTheAgentCannotReach) {
  // Floor the agent fits on (0.25 m radius) but does not reach from the first room's view
  // (cells more than two cells away from every reached one), per room: under 1 m2, the nav
  // graph builder's smallest island (the generator allows 0.5 m2 on its own grid; this
  // grid dilates from cell centres, so it blocks slightly more).
  int rooms = 0;
  for (const auto& h : *houses_) {
    const HouseGrid g = floodHouse(h);
    for (const auto& r : h.plan.rooms) {
      int pocket = 0;
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const std::size_t k = std::size_t(j) * g.nx + i;
          if (!g.free[k] || !r.interior.contains({g.x0 + i * kCell, g.y0 + j * kCell})) continue;
          bool near = false;
          for (int dj = -2; dj <= 2 && !near; ++dj)
            for (int di = -2; di <= 2 && !near; ++di) {
              const int a = i + di, b = j + dj;
              near = a >= 0 && b >= 0 && a < g.nx && b < g.ny && g.reached[std::size_t(b) * g.nx + a];
            }
          pocket += !near;
        }
      EXPECT_LT(pocket * kCell * kCell, 1.0f) << "seed " << h.params.seed << " " << r.name;
      ++rooms;
    }
  }
  EXPECT_GT(rooms, 1000);
}
