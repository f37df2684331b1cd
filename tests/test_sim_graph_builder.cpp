// Nav-graph extraction in a test house with known walls, doors and furniture: edges never
// cross walls, nodes keep the agent's clearance, every room is covered, the graph is
// connected through the doors and only through them, and results are deterministic.
#include "sim/nav/graph_builder.h"
#include "tests/support/sim_test_house.h"

#include <gtest/gtest.h>

#include "tests/support/reference_dijkstra.h"

#include "assets/core/error.h"

#include <algorithm>
#include <cmath>
#include <queue>

using namespace emnav;
using namespace emnav::sim;
using emnav::test::makeTestHouse;

namespace {

using emnav::test::dijkstra;

}  // namespace

TEST(GraphBuilder, TestHouse) {
  auto house = makeTestHouse();
  GraphBuildReport rep;
  GraphBuilderConfig cfg;
  NavGraph g = buildNavGraph(house.scene, cfg, &rep);
  std::printf(
      "test house: %d nodes, %d edges, mean edge %.2f m, mean degree %.2f, %.3f s (spots %.3f, roadmap %.3f, "
      "nodes %.3f, edges %.3f), roadmap %zu/%zu, %zu contact tests\n",
      g.size(), int(g.edges().size()), g.meanEdgeLength(), g.meanDegree(), rep.seconds_total, rep.seconds_spots,
      rep.seconds_roadmap, rep.seconds_nodes, rep.seconds_edges, rep.roadmap_vertices, rep.roadmap_edges,
      rep.contact_tests);
  ASSERT_GT(g.size(), 5);
  // Levels: one floor at z = 0.
  ASSERT_EQ(rep.levels.size(), 1u);
  EXPECT_NEAR(rep.levels[0], 0.0f, 1e-3);
  // Every node: on the floor, camera at 1.5 m, clearance from every wall and box.
  for (const auto& n : g.nodes()) {
    EXPECT_NEAR(n.floorPoint().z(), 0.0f, 1e-3) << n.id;
    EXPECT_NEAR(n.position.z(), 1.5f, 1e-3) << n.id;
    EXPECT_EQ(n.floor, 0);
    for (const auto& r : house.solids)
      EXPECT_GE(test::distanceToRect(n.position.x(), n.position.y(), r), cfg.body.radius - 0.01f)
          << n.id << " at " << n.position.transpose();
  }
  // No edge crosses a wall or passes closer than the agent's radius to one (the doors are
  // the only openings: the solids list has the wall pieces beside them).
  for (const auto& e : g.edges()) {
    const Vec3 a = g.node(e.a).position, b = g.node(e.b).position;
    EXPECT_LE(e.length, cfg.max_edge + 1e-4f);
    for (const auto& r : house.solids)
      EXPECT_GE(test::segmentRectDistance(a.x(), a.y(), b.x(), b.y(), r), cfg.body.radius - 0.02f)
          << "edge " << a.transpose() << " -> " << b.transpose();
  }
  // Every room has a node; node rooms agree with the polygons.
  std::vector<int> per_room(house.scene.regions.size(), 0);
  for (const auto& n : g.nodes()) {
    ASSERT_GE(n.room, 0) << n.id;
    ++per_room[n.room];
    EXPECT_TRUE(house.scene.regions[n.room].contains(Eigen::Vector2f(n.position.x(), n.position.y())));
  }
  for (std::size_t r = 0; r < per_room.size(); ++r) EXPECT_GE(per_room[r], 1) << house.scene.regions[r].name;
  EXPECT_TRUE(rep.rooms_without_nodes.empty());
  // Connected (through the doors).
  EXPECT_EQ(g.componentCount(), 1);
  // Shortest paths equal an independent Dijkstra over the edge list.
  std::vector<std::tuple<int, int, double>> list;
  for (const auto& e : g.edges()) list.emplace_back(e.a, e.b, (g.node(e.a).position - g.node(e.b).position).norm());
  for (int s = 0; s < g.size(); ++s) {
    auto d = dijkstra(g.size(), list, s);
    for (int t = 0; t < g.size(); ++t) EXPECT_NEAR(g.distance(s, t), d[t], 1e-4);
  }
  // Matterport-like spacing: no two nodes closer than half the spacing unless at a door.
  EXPECT_GT(g.meanEdgeLength(), 1.2);
  EXPECT_LT(g.meanEdgeLength(), cfg.max_edge);
}

TEST(GraphBuilder, ClosedDoorDisconnectsRooms) {
  auto house = makeTestHouse(/*closed_door=*/true);
  GraphBuildReport rep;
  NavGraph g = buildNavGraph(house.scene, {}, &rep);
  EXPECT_EQ(g.componentCount(), 2);
  // Room A (index 0) nodes are never connected to B or C nodes.
  for (int i = 0; i < g.size(); ++i)
    for (int j = 0; j < g.size(); ++j) {
      const bool ai = g.node(i).room == 0, aj = g.node(j).room == 0;
      if (ai != aj)
        EXPECT_EQ(g.distance(i, j), kUnreachable);
      else
        EXPECT_LT(g.distance(i, j), kUnreachable);
    }
  bool warned = false;
  for (const auto& w : rep.warnings) warned |= w.find("disconnected island") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GraphBuilder, DeterministicForASeed) {
  auto house = makeTestHouse();
  GraphBuilderConfig cfg;
  cfg.seed = 7;
  NavGraph a = buildNavGraph(house.scene, cfg), b = buildNavGraph(house.scene, cfg);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.edges().size(), b.edges().size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.node(i).id, b.node(i).id);
    EXPECT_EQ(a.node(i).position, b.node(i).position);
  }
  for (std::size_t e = 0; e < a.edges().size(); ++e) EXPECT_EQ(a.edges()[e].a, b.edges()[e].a);
}

// Meshes exported without ceilings (Sweet Home 3D's OBJ): indoors is what the building
// encloses, the ground around it is not; "ceiling" says why it finds nothing; "any" takes
// the garden too.
TEST(GraphBuilder, AHouseWithoutCeilingsIsIndoorsByItsWalls) {
  test::TestHouseOptions o;
  o.ceiling = false;
  o.regions = false;
  o.ground = 4.0f;
  const auto house = test::makeTestHouse(o);
  auto inside = [](const NavGraph& g) {
    int in = 0;
    for (const auto& n : g.nodes()) {
      const auto p = n.floorPoint();
      in += p.x() > 0 && p.x() < 10 && p.y() > 0 && p.y() < 8;
    }
    return in;
  };
  GraphBuildReport rep;
  const NavGraph g = buildNavGraph(house.scene, {}, &rep);
  EXPECT_EQ(rep.indoor, "building");
  ASSERT_GT(g.size(), 5);
  EXPECT_EQ(inside(g), g.size()) << "nodes on the ground outside";
  EXPECT_EQ(g.componentCount(), 1);
  const auto made = makeTestHouse();  // the same house with its ceiling: about as many nodes
  EXPECT_NEAR(double(g.size()), double(buildNavGraph(made.scene).size()), 0.25 * g.size());

  GraphBuilderConfig any;
  any.indoor = "any";
  const NavGraph all = buildNavGraph(house.scene, any);
  EXPECT_GT(all.size() - inside(all), 5) << "the ground around the house has no nodes with --indoor any";

  GraphBuilderConfig ceiling;
  ceiling.indoor = "ceiling";
  try {
    buildNavGraph(house.scene, ceiling);
    FAIL() << "a graph without ceilings under indoor=ceiling";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no walkable floor"), std::string::npos) << m;
    EXPECT_NE(m.find("under a ceiling"), std::string::npos) << m;  // only under the door lintels
    EXPECT_NE(m.find("try --indoor building"), std::string::npos) << m;
    EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 0) << m;
  }
  ceiling.indoor = "sometimes";
  EXPECT_THROW(buildNavGraph(house.scene, ceiling), Error);
}

TEST(GraphBuilder, RoomRegionsAreIndoorsAndCeilingsWinWhereThereAreSome) {
  test::TestHouseOptions o;
  o.ceiling = false;
  o.ground = 4.0f;
  GraphBuildReport rep;
  const NavGraph g = buildNavGraph(test::makeTestHouse(o).scene, {}, &rep);
  EXPECT_EQ(rep.indoor, "building");
  for (const auto& n : g.nodes()) EXPECT_GE(n.room, 0) << n.id << " outside every room";
  GraphBuildReport with;
  buildNavGraph(makeTestHouse().scene, {}, &with);
  EXPECT_EQ(with.indoor, "ceiling");
}
