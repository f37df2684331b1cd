// Nav graphs across floors. On generated two-floor houses: one component per house, a node
// in every room of both floors, edges that follow the walking surface of the plan (the
// floors and the stair treads, height changes within a step), and every shortest path from
// the ground floor to the upper floor through the stairs' nodes; without the stair (its
// triangles made passable: a gap) the floors fall apart. On an open stair built in code:
// the straight-move query climbs it but never steps off its open side, and no graph edge
// does.
#include "assets/scene_builder.h"
#include "scenes/house_generator.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace emnav;
using namespace emnav::sim;

namespace {

struct Built {
  scenes::House house;
  GraphBuildReport report;
  NavGraph graph;
};

scenes::House twoFloors(std::uint64_t seed) {
  scenes::HouseParams p;
  p.seed = seed;
  p.plan.floors = 2;
  p.render_colors = false;
  return scenes::generateHouse(p);
}

Built build(std::uint64_t seed, const GraphBuilderConfig& cfg = {}) {
  Built b{twoFloors(seed), {}, NavGraph(std::string(), {}, {})};
  b.graph = buildNavGraph(b.house.scene, cfg, &b.report);
  return b;
}

// The walking surfaces of the plan at (x, y): each storey's floor where a room of it (or a
// door of it) is, and the stair's tread over the stairwell.
std::vector<float> surfaces(const scenes::FloorPlan& plan, float x, float y) {
  std::vector<float> out;
  const scenes::Vec2 p(x, y);
  for (const auto& r : plan.rooms) {
    if (!r.interior.contains(p)) continue;
    if (r.type == scenes::RoomType::kStairs)
      out.push_back(plan.stairs[0].heightAt(x));
    else
      out.push_back(r.floor_z);
  }
  for (const auto& d : plan.doors)
    if (d.opening(plan.wall_thickness).contains(p)) out.push_back(float(d.level) * plan.storeyHeight());
  return out;
}

// Walks the edge a -> b in 2 cm steps on the plan's surfaces, choosing the one nearest the
// current height: false when a step changes height by more than max_step or leaves every
// surface (off a ledge, through a wall), or the walk ends off b's floor.
bool walkable(const scenes::FloorPlan& plan, const Vec3& a, const Vec3& b, float max_step) {
  float z = a.z();
  const int n = std::max(1, int(std::ceil((b - a).head<2>().norm() / 0.02f)));
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = a + (b - a) * (float(i) / float(n));
    float best = 1e9f;
    for (float s : surfaces(plan, p.x(), p.y()))
      if (std::abs(s - z) < std::abs(best - z)) best = s;
    if (std::abs(best - z) > max_step + 1e-3f) return false;
    z = best;
  }
  return std::abs(z - b.z()) < 0.1f;
}

}  // namespace

TEST(GraphFloors, GeneratedTwoFloorHousesAreJoinedThroughTheStairs) {
  for (std::uint64_t seed : {scenes::houseSeed(11, 0), scenes::houseSeed(11, 1), scenes::houseSeed(11, 2)}) {
    const Built b = build(seed);
    const auto& g = b.graph;
    const auto& plan = b.house.plan;
    const auto& st = plan.stairs.at(0);
    std::printf("seed %llu: %zu rooms, %d nodes, %d edges, mean edge %.2f m, degree %.2f, levels %zu, %.2f s\n",
                static_cast<unsigned long long>(seed), plan.rooms.size(), g.size(), int(g.edges().size()),
                g.meanEdgeLength(), g.meanDegree(), b.report.levels.size(), b.report.seconds_total);
    ASSERT_EQ(b.report.levels.size(), 2u) << seed;
    EXPECT_NEAR(b.report.levels[0], 0.0f, 1e-3f);
    EXPECT_NEAR(b.report.levels[1], plan.storeyHeight(), 1e-3f);
    EXPECT_EQ(g.componentCount(), 1) << seed;
    EXPECT_TRUE(b.report.rooms_without_nodes.empty()) << seed;
    std::vector<int> per_room(plan.rooms.size(), 0);
    for (const auto& n : g.nodes()) {
      ASSERT_GE(n.room, 0) << n.id;
      ++per_room[std::size_t(n.room)];
      // A node's floor is the storey of its room (stairs nodes: whichever end is nearer).
      if (n.room != st.room) {
        EXPECT_EQ(n.floor, plan.rooms[std::size_t(n.room)].level) << n.id;
      }
    }
    for (const auto& r : plan.rooms) EXPECT_GE(per_room[std::size_t(r.index)], 1) << seed << " " << r.name;
    EXPECT_GE(per_room[std::size_t(st.room)], 2) << "nodes on the stair";
    // Every edge follows the plan's surfaces (never off the stair, never through a floor).
    for (const auto& e : g.edges())
      EXPECT_TRUE(walkable(plan, g.node(e.a).floorPoint(), g.node(e.b).floorPoint(), 0.25f))
          << seed << ": edge " << g.node(e.a).floorPoint().transpose() << " -> "
          << g.node(e.b).floorPoint().transpose();
    // Every shortest path from a ground-floor room node to an upper-floor room node goes
    // through stairs nodes, climbing from the foot hallway to the top hallway.
    int paths = 0;
    for (int u = 0; u < g.size(); ++u)
      for (int v = 0; v < g.size(); ++v) {
        const int ru = g.node(u).room, rv = g.node(v).room;
        if (ru == st.room || rv == st.room || plan.rooms[std::size_t(ru)].level != 0 ||
            plan.rooms[std::size_t(rv)].level != 1)
          continue;
        const auto path = g.shortestPath(u, v);
        ASSERT_GE(path.size(), 3u);
        int first = -1, last = -1;
        for (std::size_t k = 0; k < path.size(); ++k)
          if (g.node(path[k]).room == st.room) last = int(k), first = first < 0 ? int(k) : first;
        ASSERT_GE(first, 1) << "no stairs node on the path";
        EXPECT_EQ(g.node(path[std::size_t(first - 1)]).room, st.foot_room);
        EXPECT_EQ(g.node(path[std::size_t(last + 1)]).room, st.top_room);
        ++paths;
      }
    EXPECT_GT(paths, 100);
  }
}

TEST(GraphFloors, WithoutTheStairTheFloorsAreDisconnected) {
  GraphBuilderConfig cfg;
  cfg.passable = {"door", "stairs"};  // the agent falls through where the treads were: a gap
  const Built b = build(scenes::houseSeed(11, 0), cfg);
  const auto& g = b.graph;
  ASSERT_EQ(b.report.levels.size(), 2u);
  std::set<int> ground, upper;
  for (int i = 0; i < g.size(); ++i) (g.node(i).floor == 0 ? ground : upper).insert(g.component(i));
  ASSERT_FALSE(upper.empty());
  for (int c : upper) EXPECT_EQ(ground.count(c), 0u) << "a component spans both floors without a stair";
  EXPECT_GE(g.componentCount(), 2);
  bool warned = false;
  for (const auto& w : b.report.warnings) warned |= w.find("disconnected island") != std::string::npos;
  EXPECT_TRUE(warned);
}

namespace {

// A 6 x 4 m hall with a free-standing open stair: ground at z = 0, 10 risers of 0.18 m
// along +x from x = 1 (treads 0.3 m, y 1..2, nothing at its sides) up to a platform slab
// at z = 1.8 over x 3.7..6, y 0..4; the ceiling at 4.5 m over everything.
assets::Scene openStair() {
  assets::SceneBuilder b;
  const int m = b.addMaterial("grey", assets::Vec3(0.7f, 0.7f, 0.7f));
  const int floor = b.addObject("floor", "floor"), stairs = b.addObject("stairs", "stairs");
  b.quad({0, 0, 0}, {6, 0, 0}, {6, 4, 0}, {0, 4, 0}, m, floor);
  for (int k = 1; k < 10; ++k)
    b.box({1.0f + 0.3f * float(k - 1), 1.0f, 0.0f}, {1.0f + 0.3f * float(k), 2.0f, 0.18f * float(k)}, m, stairs);
  b.box({3.7f, 0.0f, 1.7f}, {6.0f, 4.0f, 1.8f}, m, floor);  // the platform: a 0.1 m slab (1.7 m below it)
  b.box({-0.2f, -0.2f, -0.1f}, {6.2f, 4.2f, 4.5f}, m, floor, /*inward=*/true);  // the shell
  return b.build();
}

}  // namespace

TEST(GraphFloors, OpenStairIsClimbedButNeverLeftSideways) {
  const assets::Scene scene = openStair();
  auto mesh = std::make_shared<const CollisionMesh>(scene);
  PhysicsWorld w(mesh);
  // Up the middle of the flight from the ground to the platform, and back down.
  EXPECT_TRUE(w.canMoveStraight({0.4f, 1.5f, 0.0f}, {4.5f, 1.5f, 1.8f}));
  EXPECT_TRUE(w.canMoveStraight({4.5f, 1.5f, 1.8f}, {0.4f, 1.5f, 0.0f}));
  // Off the open side from the 6th tread (1.08 m up) to the ground beside the stair: a drop.
  EXPECT_FALSE(w.canMoveStraight({2.65f, 1.5f, 1.08f}, {2.65f, 3.2f, 0.0f}));
  // From the platform diagonally down to the ground beside the flight.
  EXPECT_FALSE(w.canMoveStraight({4.2f, 3.0f, 1.8f}, {1.5f, 3.3f, 0.0f}));
  // From the ground up onto the side of a high tread: a riser too tall.
  EXPECT_FALSE(w.canMoveStraight({2.65f, 3.2f, 0.0f}, {2.65f, 1.5f, 1.08f}));

  GraphBuildReport rep;
  GraphBuilderConfig cfg;
  cfg.indoor = "ceiling";
  NavGraph g = buildNavGraph(scene, cfg, &rep, mesh);
  ASSERT_EQ(rep.levels.size(), 2u);
  EXPECT_EQ(g.componentCount(), 1);
  int ground = 0, upper = 0;
  for (const auto& n : g.nodes()) (n.floorPoint().z() < 0.9f ? ground : upper)++;
  EXPECT_GT(ground, 2);
  EXPECT_GT(upper, 1);
  // An edge that changes height stays over the flight (y in 1..2) wherever it is above the
  // ground and off the platform, i.e. it never passes the open side in the air.
  for (const auto& e : g.edges()) {
    const Vec3 a = g.node(e.a).floorPoint(), b = g.node(e.b).floorPoint();
    if (std::abs(a.z() - b.z()) < 0.3f) continue;
    for (int i = 0; i <= 50; ++i) {
      const Vec3 p = a + (b - a) * (float(i) / 50.0f);
      if (p.x() > 1.0f && p.x() < 3.7f) {
        EXPECT_TRUE(p.y() >= 1.0f && p.y() <= 2.0f) << a.transpose() << " -> " << b.transpose();
      }
    }
  }
}
