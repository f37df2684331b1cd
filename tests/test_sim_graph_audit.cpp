// emnav audit's wall check on stairs: the floor under a sloped edge is walked over the treads,
// so a wall under a landing that the stair climbs over is not a crossing (the Sweet Home 3D
// Mezzanine house's level-0 wall under its upper floor's edge), while a wall across the same
// flight, and one across a level edge, still are; a drawn stair's edges (0.35 m risers) are
// walked from either end. Other geometry than walls and doors is checked the same way.
#include "assets/scene_builder.h"
#include "sim/nav/graph_audit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace emnav;
using namespace emnav::sim;

namespace {

// Five 0.2 m steps over the first metre, then a landing at 1 m to x = 6; a wall across the
// flight at x = 2 from the floor to `wall_top`, in a walled hall.
assets::Scene stairScene(float wall_top) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("concrete", Vec3(0.6f, 0.6f, 0.6f));
  b.box({-1, -2, -0.2f}, {7, 2, 0.0f}, m, b.addObject("floor_0", "floor"));
  const int stairs = b.addObject("stairs_0", "stairs");
  for (int k = 0; k < 5; ++k) b.box({0.2f * float(k), -1, 0}, {0.2f * float(k + 1), 1, 0.2f * float(k + 1)}, m, stairs);
  b.box({1.0f, -1, 0}, {6.0f, 1, 1.0f}, m, stairs);
  b.box({1.95f, -2, 0}, {2.05f, 2, wall_top}, m, b.addObject("wall_1", "wall"));
  return b.build();
}

NavNode node(const std::string& id, float x, float floor_z) {
  NavNode n;
  n.id = id;
  n.position = Vec3(x, 0, floor_z + 1.5f);
  n.pose.block<3, 1>(0, 3) = n.position;
  return n;
}

// One edge between two floor points.
std::size_t crossings(const assets::Scene& scene, float x0, float z0, float x1, float z1) {
  const NavGraph g("s", {node("a", x0, z0), node("b", x1, z1)}, {{0, 1}});
  return auditGraph(scene, g).crossings.size();
}

}  // namespace

TEST(GraphAudit, AStairEdgeFollowsTheTreadsNotTheChord) {
  // The chord from the stair's foot (-0.5, 0 m) to the landing (5.5, 1 m) is 0.42 m up at the
  // wall, so 0.3 m above it (0.72 m) meets a wall that ends at 0.99 m under the landing. The
  // treads there are at 1 m: the body (1.3 m) clears the wall.
  EXPECT_EQ(crossings(stairScene(0.99f), -0.5f, 0.0f, 5.5f, 1.0f), 0u);
  // A wall 2.5 m high across the flight blocks it, and so does one that stands 0.4 m above
  // the landing.
  EXPECT_EQ(crossings(stairScene(2.5f), -0.5f, 0.0f, 5.5f, 1.0f), 1u);
  EXPECT_EQ(crossings(stairScene(1.4f), -0.5f, 0.0f, 5.5f, 1.0f), 1u);
  // Level edges on the landing: across the wall, and short of it.
  EXPECT_EQ(crossings(stairScene(2.5f), 1.2f, 1.0f, 3.2f, 1.0f), 1u);
  EXPECT_EQ(crossings(stairScene(2.5f), 1.2f, 1.0f, 1.8f, 1.0f), 0u);
}

// Geometry other than walls: an edge through a table is a crossing of "table" (a mesh that
// names no walls is checked too), one through a door's leaf and frame is none, one passing
// under a shelf at 1.6 m none (the check spans 0.3-1.5 m above the floor).
TEST(GraphAudit, EdgesThroughOtherGeometryAreFoundButNotThroughDoors) {
  auto scene = [](const std::string& category, float z0, float z1) {
    assets::SceneBuilder b;
    const int m = b.addMaterial("wood", Vec3(0.6f, 0.5f, 0.4f));
    b.box({-1, -2, -0.2f}, {7, 2, 0.0f}, m, b.addObject("floor_0", "floor"));
    b.box({2.8f, -0.5f, z0}, {3.2f, 0.5f, z1}, m, b.addObject("thing", category));
    return b.build();
  };
  auto other = [](const assets::Scene& s) {
    const NavGraph g("s", {node("a", 0.5f, 0), node("b", 5.5f, 0)}, {{0, 1}});
    return auditGraph(s, g).other_crossings;
  };
  const auto table = other(scene("table", 0, 0.75f));
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].category, "table");
  EXPECT_FLOAT_EQ(table[0].height, 0.3f);
  EXPECT_TRUE(other(scene("door", 0, 2.0f)).empty());
  EXPECT_TRUE(other(scene("shelf", 1.6f, 1.7f)).empty());
  EXPECT_EQ(auditGraph(scene("table", 0, 0.75f), NavGraph("s", {node("a", 0.5f, 0), node("b", 5.5f, 0)}, {{0, 1}}))
                .crossings.size(),
            0u)
      << "no wall";
}

namespace {

// A floor and a flight of 8 risers of 0.35 m on 0.28 m treads up to a landing 2.8 m up (the
// storey above's floor); returns the material.
int drawnStair(assets::SceneBuilder& b) {
  const int m = b.addMaterial("concrete", Vec3(0.6f, 0.6f, 0.6f));
  b.box({-1, -2, -0.2f}, {9, 2, 0.0f}, m, b.addObject("floor_0", "floor"));
  const int stairs = b.addObject("stairs_0", "stairs");
  for (int k = 0; k < 8; ++k)
    b.box({0.28f * float(k), -1, 0}, {0.28f * float(k + 1), 1, 0.35f * float(k + 1)}, m, stairs);
  b.box({2.24f, -1, 0}, {8.0f, 1, 2.8f}, m, stairs);
  return m;
}

}  // namespace

// A stair drawn with every other riser (0.35 m, as Allplan's IFC2x export draws Smiley West's):
// walking it, the foot is lifted onto each tread before the body moves on, so its risers are no
// crossing; a box standing on a tread, too high to step onto, still is.
TEST(GraphAudit, TallDrawnRisersAreNoCrossingButWhatStandsOnTheTreadsIs) {
  auto scene = [](bool box_on_tread) {
    assets::SceneBuilder b;
    const int m = drawnStair(b);
    if (box_on_tread) b.box({1.15f, -0.3f, 1.75f}, {1.35f, 0.3f, 2.45f}, m, b.addObject("crate", "furniture"));
    return b.build();
  };
  // Ten edges up the flight from feet 1 cm apart: the walk's 10 cm samples fall at every
  // distance before a riser, so a check from the lower tread would meet some riser's top edge.
  auto other = [](const assets::Scene& s) {
    std::vector<NavNode> nodes;
    std::vector<std::pair<int, int>> edges;
    for (int j = 0; j < 10; ++j) {
      nodes.push_back(node("a" + std::to_string(j), -0.5f - 0.01f * float(j), 0));
      nodes.push_back(node("b" + std::to_string(j), 4.0f, 2.8f));
      edges.push_back({2 * j, 2 * j + 1});
    }
    return auditGraph(s, NavGraph("s", nodes, edges)).other_crossings;
  };
  EXPECT_TRUE(other(scene(false)).empty());
  const auto blocked = other(scene(true));
  ASSERT_EQ(blocked.size(), 10u);
  for (const WallCrossing& x : blocked) EXPECT_EQ(x.category, "furniture");
}

// The same drawn stair's edges between treads, each given from its upper end and from its lower
// one, ending anywhere on a tread (a front edge included, where the walk's last step is a whole
// drawn riser): walked either way, none is a crossing.
TEST(GraphAudit, ADrawnStairsEdgesWalkedEitherWayAreNoCrossing) {
  assets::SceneBuilder b;
  drawnStair(b);
  const assets::Scene scene = b.build();
  std::vector<NavNode> nodes;
  std::vector<std::pair<int, int>> edges;
  auto on = [&](float x) {  // a node on the tread or floor under x
    const int k = std::clamp(int(std::floor(x / 0.28f)), -1, 8);
    nodes.push_back(node("n" + std::to_string(nodes.size()), x, 0.35f * float(k + 1)));
    return int(nodes.size()) - 1;
  };
  for (float lo : {-0.4f, 0.01f, 0.15f, 0.27f, 0.55f})
    for (float hi : {0.85f, 1.0f, 1.13f, 1.41f, 1.69f, 2.3f}) {
      const int a = on(lo), c = on(hi);
      edges.push_back({a, c});
      const int d = on(hi), e = on(lo);
      edges.push_back({d, e});
    }
  const GraphAudit audit = auditGraph(scene, NavGraph("s", nodes, edges));
  EXPECT_EQ(audit.edges_checked, int(edges.size()));
  EXPECT_TRUE(audit.other_crossings.empty()) << audit.other_crossings.size() << " of " << edges.size();
}

// An island in no room of a file that has rooms (floor outside the building under a balcony or
// an overhang, as round Smiley West's basement) is named so, not as a storey cut off.
TEST(GraphAudit, AnIslandInNoRoomOfTheFileIsNamedSo) {
  auto audit = [](int island_room) {
    assets::SceneBuilder b;
    const int m = b.addMaterial("concrete", Vec3(0.6f, 0.6f, 0.6f));
    b.box({-1, -2, -0.2f}, {12, 2, 0.0f}, m, b.addObject("floor_0", "floor"));
    assets::Region r;
    r.label = "living room", r.name = "living", r.polygon = {{-1, -2}, {5, -2}, {5, 2}, {-1, 2}};
    b.addRegion(r);
    std::vector<NavNode> nodes = {node("a", 0.5f, 0), node("b", 2.5f, 0), node("c", 8, -0.3f), node("d", 10, -0.3f)};
    nodes[0].room = nodes[1].room = 0;
    nodes[2].room = nodes[3].room = island_room;
    nodes[2].floor = nodes[3].floor = 1;
    return auditGraph(b.build(), NavGraph("s", nodes, {{0, 1}, {2, 3}})).components;
  };
  const auto outside = audit(-1), inside = audit(0);
  ASSERT_EQ(outside.size(), 2u);
  EXPECT_EQ(outside[1].reason.rfind("in no room of the file", 0), 0u) << outside[1].reason;
  ASSERT_EQ(inside.size(), 2u);
  EXPECT_EQ(inside[1].reason, "a level of its own, and the scene has no stairs");
}
