// Generated houses, 200 seeds: every room reachable by the agent (a flood fill on a 5 cm
// occupancy grid with the agent's 0.25 m radius, obstacles = walls and furniture footprints
// from the built triangles), furniture not overlapping, doors not blocked, every room
// labelled with a polygon that matches its floor triangles, and the plan rules.
#include "assets/error.h"
#include "scenes/house_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

using namespace emnav;
using scenes::Rect;

namespace {

constexpr float kCell = 0.05f;
constexpr float kAgentRadius = 0.25f;

bool isStructure(const std::string& cat) { return cat == "floor" || cat == "wall" || cat == "ceiling" || cat == "door"; }

// Plan rectangle of an object's built triangles.
Rect planBounds(const assets::Object& o) { return {o.bounds.min.x(), o.bounds.min.y(), o.bounds.max.x(), o.bounds.max.y()}; }

struct HouseGrid {
  int nx = 0, ny = 0;
  float x0 = 0, y0 = 0;
  std::vector<std::uint8_t> free, reached;
  bool cell(float x, float y, int& i, int& j) const {
    i = int(std::lround((x - x0) / kCell)), j = int(std::lround((y - y0) / kCell));
    return i >= 0 && j >= 0 && i < nx && j < ny;
  }
  bool reachedAt(float x, float y) const {
    int i, j;
    return cell(x, y, i, j) && reached[std::size_t(j) * nx + i];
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
  const int rad = int(std::ceil(kAgentRadius / kCell));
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
      if (!edge) continue;
      for (int dj = -rad; dj <= rad; ++dj)
        for (int di = -rad; di <= rad; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
          if (float(di * di + dj * dj) * kCell * kCell < kAgentRadius * kAgentRadius) g.free[std::size_t(b) * g.nx + a] = 0;
        }
    }
  g.reached.assign(n, 0);
  int si, sj;
  const auto& v0 = h.views.at(0).position;
  if (!g.cell(v0.x(), v0.y(), si, sj) || !g.free[std::size_t(sj) * g.nx + si]) return g;
  std::vector<int> stack{sj * g.nx + si};
  g.reached[std::size_t(stack[0])] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int i = c % g.nx, j = c / g.nx;
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k) {
      if (ni[k] < 0 || nj[k] < 0 || ni[k] >= g.nx || nj[k] >= g.ny) continue;
      const std::size_t m = std::size_t(nj[k]) * g.nx + ni[k];
      if (g.free[m] && !g.reached[m]) g.reached[m] = 1, stack.push_back(int(m));
    }
  }
  return g;
}

float triArea(const assets::Scene& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return 0.5f * (s.positions[tri[1]] - s.positions[tri[0]]).cross(s.positions[tri[2]] - s.positions[tri[0]]).norm();
}

const std::vector<std::string>& allowedLabels() {
  static const std::vector<std::string> v = {"living room", "kitchen", "dining room", "bedroom", "bathroom", "toilet",
                                             "office", "hallway", "laundry room", "closet", "entryway", "stairs"};
  return v;
}

class Houses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    houses_ = new std::vector<scenes::House>();
    for (int i = 0; i < 200; ++i) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(12345, i);
      p.render_colors = false;  // colours are tested in test_houses_output
      houses_->push_back(scenes::generateHouse(p));
    }
  }
  static void TearDownTestSuite() {
    delete houses_;
    houses_ = nullptr;
  }
  static std::vector<scenes::House>* houses_;
};
std::vector<scenes::House>* Houses::houses_ = nullptr;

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
    std::function<int(int)> find = [&](int x) { return comp[std::size_t(x)] == x ? x : comp[std::size_t(x)] = find(comp[std::size_t(x)]); };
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
            << "seed " << h.params.seed << ": " << s.objects[std::size_t(h.furniture_object[i] - 1)].name << " overlaps "
            << s.objects[std::size_t(h.furniture_object[j] - 1)].name;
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
      EXPECT_NEAR(floor_area[std::size_t(r.id)], r.area(), 1e-4 * r.area()) << "seed " << h.params.seed << " " << r.name;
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
      if (r.type == scenes::RoomType::kKitchen) EXPECT_TRUE(in.count("fridge") && in.count("stove")) << "seed " << h.params.seed;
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
              scenes::furnitureCategories().end()) << c;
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
