// The physics world and continuous motion against analytic geometry: a wall, steps of 0.2 m
// and 0.4 m, a ledge, a steep ramp.
#include "assets/scene_builder.h"
#include "sim/nav/continuous_agent.h"
#include "sim/nav/physics_world.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav;
using namespace emnav::sim;
using assets::Vec3;

namespace {

struct World {
  std::shared_ptr<const CollisionMesh> mesh;
  std::unique_ptr<PhysicsWorld> pw;
};

// A 10 x 10 m floor at z = 0 (x, y in -5..5) with a ceiling, plus extra boxes.
World makeWorld(const std::vector<std::pair<Vec3, Vec3>>& boxes, bool floor = true) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(0.5f, 0.5f, 0.5f));
  if (floor) b.box(Vec3(-5, -5, -0.1f), Vec3(5, 5, 0), m, b.addObject("floor", "floor"));
  b.box(Vec3(-5, -5, 2.7f), Vec3(5, 5, 2.8f), m, b.addObject("ceiling", "ceiling"));
  for (const auto& [lo, hi] : boxes) b.box(lo, hi, m, b.addObject("box", "box"));
  World w;
  w.mesh = std::make_shared<const CollisionMesh>(b.build());
  w.pw = std::make_unique<PhysicsWorld>(w.mesh);
  return w;
}

const float kR = AgentBody{}.radius;

}  // namespace

TEST(PhysicsWorld, FitsFloorAndRays) {
  World w = makeWorld({{Vec3(2, -5, 0), Vec3(2.2f, 5, 2.7f)}});
  EXPECT_TRUE(w.pw->fits(Vec3(0, 0, 0)));
  EXPECT_TRUE(w.pw->fits(Vec3(2 - kR - 0.01f, 0, 0)));
  EXPECT_FALSE(w.pw->fits(Vec3(2 - kR + 0.01f, 0, 0)));
  EXPECT_FALSE(w.pw->fits(Vec3(0, 0, 1.5f)));  // head through the ceiling
  auto f = w.pw->floorBelow(Vec3(0.3f, -1, 1.0f));
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->z(), 0.0f, 1e-4);
  EXPECT_NEAR(f->x(), 0.3f, 1e-5);
  EXPECT_FALSE(w.pw->floorBelow(Vec3(0, 0, 1.0f), 0.5f));  // too short a ray
  auto h = w.pw->ray(Vec3(0, 0, 1), Vec3(5, 0, 1));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->point.x(), 2.0f, 1e-4);
  EXPECT_NEAR(h->normal.x(), -1.0f, 1e-4);
}

TEST(PhysicsWorld, SteepRampIsNotFloor) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(0.5f, 0.5f, 0.5f));
  const int o = b.addObject("ramp", "floor");
  // 45 degrees: rises 2 m over 2 m; and 20 degrees next to it.
  b.quad(Vec3(0, 0, 0), Vec3(2, 0, 2), Vec3(2, 1, 2), Vec3(0, 1, 0), m, o);
  const float t20 = std::tan(20.0f * float(M_PI) / 180.0f) * 2.0f;
  b.quad(Vec3(0, 2, 0), Vec3(2, 2, t20), Vec3(2, 3, t20), Vec3(0, 3, 0), m, o);
  auto mesh = std::make_shared<const CollisionMesh>(b.build());
  PhysicsWorld pw(mesh);
  ASSERT_TRUE(pw.ray(Vec3(1, 0.5f, 3), Vec3(1, 0.5f, -1)));  // the 45-degree face is there
  EXPECT_FALSE(pw.floorBelow(Vec3(1, 0.5f, 3), 4.0f));       // but too steep
  auto f = pw.floorBelow(Vec3(1, 2.5f, 3), 4.0f);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->z(), t20 / 2, 1e-3);
}

TEST(PhysicsWorld, StraightMovesStepsAndLedges) {
  // A 0.2 m step at x >= 1 for y < 0, a 0.4 m step at x >= 1 for y > 0.
  World w = makeWorld({{Vec3(1, -5, 0), Vec3(5, -0.01f, 0.2f)}, {Vec3(1, 0.01f, 0), Vec3(5, 5, 0.4f)}});
  EXPECT_TRUE(w.pw->canMoveStraight(Vec3(-2, -2, 0), Vec3(3, -2, 0.2f)));
  EXPECT_TRUE(w.pw->canMoveStraight(Vec3(3, -2, 0.2f), Vec3(-2, -2, 0)));  // and down
  EXPECT_FALSE(w.pw->canMoveStraight(Vec3(-2, 2, 0), Vec3(3, 2, 0.4f)));
  EXPECT_FALSE(w.pw->canMoveStraight(Vec3(3, 2, 0.4f), Vec3(-2, 2, 0)));  // 0.4 m drop
  // Ending on the wrong floor height is not reaching b.
  EXPECT_FALSE(w.pw->canMoveStraight(Vec3(-2, -2, 0), Vec3(3, -2, 0.0f)));
  World ledge = makeWorld({{Vec3(-5, -5, -0.1f), Vec3(1, 5, 0)}, {Vec3(-5, -5, -1.1f), Vec3(5, 5, -1.0f)}}, false);
  EXPECT_FALSE(ledge.pw->canMoveStraight(Vec3(0, 0, 0), Vec3(3, 0, -1.0f)));
  EXPECT_TRUE(ledge.pw->canMoveStraight(Vec3(-2, 0, 0), Vec3(0.9f, 0, 0)));
}

TEST(ContinuousAgent, StopsAtAWallAndSlidesAlongIt) {
  World w = makeWorld({{Vec3(2, -5, 0), Vec3(2.2f, 5, 2.7f)}});
  ContinuousAgent a(*w.pw);
  a.reset(Vec3(0, 0, 0.5f), float(M_PI / 2));  // facing +x
  EXPECT_NEAR(a.floorPoint().z(), 0.0f, 1e-4);
  MoveResult r = a.moveForward(5.0f);
  EXPECT_TRUE(r.collided);
  EXPECT_TRUE(r.blocked);
  EXPECT_NEAR(a.floorPoint().x(), 2.0f - kR, 5e-3);
  EXPECT_NEAR(a.floorPoint().y(), 0.0f, 1e-3);
  EXPECT_NEAR(r.moved, 2.0f - kR, 5e-3);
  // Oblique: 45 degrees between +y and +x. Reaches the wall after 1.75 * sqrt(2) m, then
  // slides along +y with the tangential part of the rest: (4 - 2.475) / sqrt(2).
  a.reset(Vec3(0, 0, 0.5f), float(M_PI / 4));
  r = a.moveForward(4.0f);
  EXPECT_TRUE(r.collided);
  const float hit = (2.0f - kR) * std::sqrt(2.0f);
  EXPECT_NEAR(a.floorPoint().x(), 2.0f - kR, 5e-3);
  EXPECT_NEAR(a.floorPoint().y(), (2.0f - kR) + (4.0f - hit) / std::sqrt(2.0f), 0.03);
  // Backing away and turning.
  a.turn(float(M_PI / 4));  // now facing +x again
  EXPECT_NEAR(a.heading(), M_PI / 2, 1e-5);
  r = a.moveForward(-1.0f);
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(a.floorPoint().x(), 2.0f - kR - 1.0f, 5e-3);
}

TEST(ContinuousAgent, StepsUpSmallStepsNotLargeOnes) {
  World w = makeWorld({{Vec3(1, -5, 0), Vec3(5, -0.01f, 0.2f)}, {Vec3(1, 0.01f, 0), Vec3(5, 5, 0.4f)}});
  ContinuousAgent a(*w.pw);
  a.reset(Vec3(0, -2, 0), float(M_PI / 2));
  MoveResult r = a.moveForward(2.0f);
  EXPECT_FALSE(r.blocked);
  EXPECT_NEAR(a.floorPoint().x(), 2.0f, 1e-3);
  EXPECT_NEAR(a.floorPoint().z(), 0.2f, 1e-3);
  // And down again.
  a.turn(float(M_PI));
  a.moveForward(2.0f);
  EXPECT_NEAR(a.floorPoint().z(), 0.0f, 1e-3);
  // The 0.4 m step stops the capsule where its lower cap touches the step's edge.
  a.reset(Vec3(0, 2, 0), float(M_PI / 2));
  r = a.moveForward(2.0f);
  EXPECT_TRUE(r.blocked);
  EXPECT_NEAR(a.floorPoint().z(), 0.0f, 1e-3);
  const float cap = std::sqrt(kR * kR - (AgentBody{}.max_step + kR - 0.4f) * (AgentBody{}.max_step + kR - 0.4f));
  EXPECT_NEAR(a.floorPoint().x(), 1.0f - cap, 5e-3);
}

TEST(ContinuousAgent, DoesNotWalkOffALedge) {
  World w = makeWorld({{Vec3(-5, -5, -0.1f), Vec3(1, 5, 0)}, {Vec3(-5, -5, -1.1f), Vec3(5, 5, -1.0f)}}, false);
  ContinuousAgent a(*w.pw);
  a.reset(Vec3(0, 0, 0.2f), float(M_PI / 2));
  MoveResult r = a.moveForward(3.0f);
  EXPECT_TRUE(r.blocked);
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(a.floorPoint().z(), 0.0f, 1e-4);
  EXPECT_LE(a.floorPoint().x(), 1.0f + 1e-3f);
  EXPECT_GT(a.floorPoint().x(), 0.9f);
}

TEST(ContinuousAgent, SnapsToTheNearestNodeOnItsFloor) {
  World w = makeWorld({});
  ContinuousAgent a(*w.pw);
  a.reset(Vec3(1, 1, 0), 0);
  std::vector<NavNode> nodes(3);
  nodes[0].id = "a", nodes[0].position = Vec3(0, 0, 1.5f);
  nodes[1].id = "b", nodes[1].position = Vec3(1.2f, 1.1f, 4.5f);  // the floor above
  nodes[2].id = "c", nodes[2].position = Vec3(2, 2, 1.5f);
  NavGraph g("snap", nodes, {});
  EXPECT_EQ(a.snap(g), 0);  // a and c tie at sqrt(2); lower index wins
  a.reset(Vec3(1.6f, 1.5f, 0), 0);
  EXPECT_EQ(a.snap(g), 2);
}
