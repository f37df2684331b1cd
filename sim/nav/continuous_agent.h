// Continuous motion in a scene (as VLN-CE): moveForward(metres) and turn(radians) for a
// capsule agent under Bullet collision. The agent slides along walls, follows the floor,
// steps up and down steps of at most max_step, climbs stairs by the stair rule
// (physics_world.h), and refuses to walk off a ledge or into a gap. Its pose can be snapped to the nearest nav-graph
// node.
//
// Holds a reference to a PhysicsWorld, which is not thread-safe: one world per thread.
#pragma once

#include "sim/nav/nav_graph.h"
#include "sim/nav/physics_world.h"

namespace emnav::sim {

struct MoveResult {
  float moved = 0.0f;     // horizontal distance travelled (m)
  bool collided = false;  // touched a wall or an obstacle (and slid, or stopped)
  bool blocked = false;   // stopped before the requested distance
};

class ContinuousAgent {
 public:
  explicit ContinuousAgent(const PhysicsWorld& world);
  // Places the agent on the floor under `p` (searching 2 m down from p + max_step); throws
  // emnav::Error when there is no floor or the agent does not fit there.
  void reset(const Vec3& p, float heading);
  // Walks `metres` along the current heading (negative: backwards).
  MoveResult moveForward(float metres);
  // Turns clockwise (MatterSim heading convention) by `radians`.
  void turn(float radians);

  const Vec3& floorPoint() const { return pos_; }
  Vec3 camera() const { return pos_ + Vec3(0, 0, world_.body().camera_height); }
  float heading() const { return heading_; }  // [0, 2pi)
  // The node nearest the agent among those on its floor (|dz| < 1 m between floor points),
  // by horizontal distance; -1 when none.
  int snap(const NavGraph& g) const;

 private:
  const PhysicsWorld& world_;
  Vec3 pos_ = Vec3::Zero();
  float heading_ = 0.0f;
};

}  // namespace emnav::sim
