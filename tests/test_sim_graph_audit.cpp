// emnav audit's wall check on stairs: the floor under a sloped edge is walked over the treads,
// so a wall under a landing that the stair climbs over is not a crossing (the Sweet Home 3D
// Mezzanine house's level-0 wall under its upper floor's edge), while a wall across the same
// flight, and one across a level edge, still are.
#include "assets/scene_builder.h"
#include "sim/nav/graph_audit.h"

#include <gtest/gtest.h>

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
