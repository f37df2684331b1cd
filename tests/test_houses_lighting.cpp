// `--light homes` (scenes/house_lighting.h): windows only in outside walls, clear of doors,
// with their sills by room; a lamp on each room's ceiling; baked light on every vertex; the
// windows and shades out of the walkable space, and the graph as whole as the same house's with
// the headlight; the rest of the house (plan, furniture) the same draw; house.json says so.
#include "scenes/house_generator.h"
#include "scenes/house_lighting.h"
#include "scenes/layouts.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <set>

using namespace emnav;
using scenes::RoomType;

namespace {

scenes::House house(std::uint64_t seed, const std::string& light) {
  scenes::HouseParams hp;
  hp.seed = seed;
  hp.plan.generator = "homes";
  hp.plan.floors = 0;
  hp.render_colors = false;
  hp.light = light;
  return scenes::generateHouse(hp);
}

}  // namespace

TEST(HouseLighting, WindowsAreInOutsideWallsOnlyClearOfDoors) {
  int windows = 0, rooms_with = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    scenes::Rng rng(seed);
    scenes::FloorPlanParams p;
    p.generator = "homes", p.floors = 0;
    const scenes::FloorPlan plan = scenes::generateFloorPlan(p, rng);
    const std::vector<scenes::Window> ws = scenes::planWindows(plan);
    std::set<int> lit_rooms;
    for (const scenes::Window& w : ws) {
      const scenes::Room& r = plan.rooms[std::size_t(w.room)];
      lit_rooms.insert(w.room);
      EXPECT_NE(r.type, RoomType::kCloset);
      EXPECT_NE(r.type, RoomType::kStairs);
      EXPECT_GE(w.hi - w.lo, 0.6f);
      EXPECT_NEAR(w.z0 - r.floor_z,
                  r.type == RoomType::kBathroom || r.type == RoomType::kToilet ? 1.5f
                  : r.type == RoomType::kKitchen                               ? 1.05f
                                                                               : 0.9f,
                  1e-5f);
      // 0.3 m outside the wall at the window's middle, at its mid height: no indoor room there.
      const float mid = 0.5f * (w.lo + w.hi), out = 0.3f + 0.5f * plan.wall_thickness;
      const scenes::Vec2 q = w.side == 0   ? scenes::Vec2(mid, r.cell.y0 - out)
                             : w.side == 1 ? scenes::Vec2(r.cell.x1 + out, mid)
                             : w.side == 2 ? scenes::Vec2(mid, r.cell.y1 + out)
                                           : scenes::Vec2(r.cell.x0 - out, mid);
      const float z = 0.5f * (w.z0 + w.z1);
      for (const scenes::Room& o : plan.rooms)
        if (!scenes::isOutdoorRoom(o.type) && o.cell.contains(q) && z > o.floor_z && z < o.floor_z + plan.roomHeight(o))
          ADD_FAILURE() << "seed " << seed << ": window of " << r.name << " opens into " << o.name;
      // Clear of the room's doors on that wall by 0.2 m.
      for (int di : r.doors) {
        const scenes::Door& d = plan.doors[std::size_t(di)];
        const float edge = w.side == 0 ? r.cell.y0 : w.side == 1 ? r.cell.x1 : w.side == 2 ? r.cell.y1 : r.cell.x0;
        if (d.vertical != (w.side == 1 || w.side == 3) || std::abs(d.line - edge) > 1e-3f) continue;
        EXPECT_TRUE(w.hi + 0.2f <= d.lo + 1e-4f || w.lo - 0.2f >= d.hi - 1e-4f) << "seed " << seed << " " << r.name;
      }
    }
    windows += int(ws.size());
    rooms_with += int(lit_rooms.size());
  }
  EXPECT_GT(windows, 12 * 5);  // several a house
  EXPECT_GT(rooms_with, 12 * 4);
}

TEST(HouseLighting, TheGraphAndTheRestOfTheHouseAreThoseOfTheHeadlitHouse) {
  for (std::uint64_t seed : {2, 5}) {
    const scenes::House flat = house(seed, "flat"), lit = house(seed, "homes");
    ASSERT_TRUE(flat.scene.light.empty());
    ASSERT_EQ(lit.scene.light.size(), lit.scene.positions.size());
    EXPECT_EQ(lit.plan.rooms.size(), flat.plan.rooms.size());
    // The same furniture, but for paintings and mirrors where a window now is.
    std::size_t j = 0;
    for (const auto& it : flat.furniture) {
      if (j < lit.furniture.size() && lit.furniture[j].category == it.category &&
          lit.furniture[j].footprint.x0 == it.footprint.x0 && lit.furniture[j].footprint.y0 == it.footprint.y0) {
        ++j;
        continue;
      }
      EXPECT_TRUE(it.category == "painting" || it.category == "mirror") << "seed " << seed << ": " << it.category;
    }
    EXPECT_EQ(j, lit.furniture.size());
    int windows = 0, lamps = 0;
    for (const auto& o : lit.scene.objects) {
      const std::string& c = lit.scene.categories[std::size_t(o.category)];
      windows += c == "window", lamps += o.name.rfind("ceiling_lamp_", 0) == 0;
    }
    EXPECT_GT(windows, 2);
    EXPECT_GT(lamps, 3);
    EXPECT_EQ(scenes::houseInfo(lit)["params"]["light"], "homes");
    EXPECT_FALSE(scenes::houseInfo(flat)["params"].contains("light"));
    // Lit: darker in places, bright at windows and lamps.
    float lo = 1, hi = 0;
    for (const auto& l : lit.scene.light) lo = std::min(lo, l.x()), hi = std::max(hi, l.x());
    EXPECT_LT(lo, 0.3f);
    EXPECT_GT(hi, 0.8f);
    // Panes and frames lie in their walls' planes, shades above head height: nothing reaches
    // into the walkable space. (The graph itself is not the same graph: the roadmap's sampling
    // is chaotic in the mesh's triangulation, which subdivision changes.)
    for (std::size_t t = 0; t < lit.scene.triangles.size(); ++t) {
      const int o = lit.scene.triangle_object[t];
      if (o <= 0) continue;
      const auto& obj = lit.scene.objects[std::size_t(o - 1)];
      const std::string& c = lit.scene.categories[std::size_t(obj.category)];
      if (c == "window") EXPECT_LT(std::abs(lit.scene.faceNormal(t).z()), 1e-4f);
      if (obj.name.rfind("ceiling_lamp_", 0) != 0) continue;
      const auto& r = lit.plan.rooms[std::size_t(obj.region)];
      for (int k = 0; k < 3; ++k)
        EXPECT_GE(lit.scene.positions[std::size_t(lit.scene.triangles[t][k])].z() - r.floor_z,
                  lit.plan.roomHeight(r) - 0.0601f)
            << obj.name;
    }
    EXPECT_EQ(scenes::houseInfo(lit)["windows"].size(), lit.windows.size());
    EXPECT_LE(lit.windows.size(), scenes::planWindows(lit.plan).size());
    for (const auto& w : lit.windows) {  // each pane in the plane of its room's wall face
      const auto& I = lit.plan.rooms[std::size_t(w.room)].interior;
      const float face = w.side == 0 ? I.y0 : w.side == 1 ? I.x1 : w.side == 2 ? I.y1 : I.x0;
      bool found = false;
      for (const auto& o : lit.scene.objects) {
        if (lit.scene.categories[std::size_t(o.category)] != "window" || o.region != w.room) continue;
        const float lo = w.side % 2 ? o.bounds.min.x() : o.bounds.min.y(),
                    hi = w.side % 2 ? o.bounds.max.x() : o.bounds.max.y();
        found = found || (std::abs(lo - face) < 1e-5f && std::abs(hi - face) < 1e-5f);
      }
      EXPECT_TRUE(found) << "seed " << seed << ": no pane in the wall of room " << w.room;
    }
    // And the lit house is one graph over every room, as the headlit one is.
    sim::GraphBuilderConfig cfg;
    cfg.scan = "homes";
    cfg.indoor = "rooms", cfg.passage_spots = true;
    const sim::NavGraph a = sim::buildNavGraph(flat.scene, cfg), b = sim::buildNavGraph(lit.scene, cfg);
    EXPECT_EQ(a.componentCount(), 1);
    EXPECT_EQ(b.componentCount(), 1);
    std::set<int> ra, rb;
    for (const auto& n : a.nodes()) ra.insert(n.room);
    for (const auto& n : b.nodes()) rb.insert(n.room);
    EXPECT_EQ(ra, rb) << "seed " << seed;
    EXPECT_NEAR(double(b.size()), double(a.size()), 0.15 * a.size()) << "seed " << seed;
  }
}

TEST(HouseLighting, DeterministicPerSeed) {
  const scenes::House a = house(7, "homes"), b = house(7, "homes");
  EXPECT_EQ(a.scene.light, b.scene.light);
  EXPECT_EQ(a.scene.positions, b.scene.positions);
}
