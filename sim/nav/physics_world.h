// The scene as a Bullet collision world (static triangle mesh BVH) and the agent as a capsule.
//
// Positions passed to the queries are *floor points*: where the agent's feet touch the floor.
// The capsule stands on a floor point raised by `max_step` (so steps and thresholds lower
// than that never block it) and reaches up to `height`.
//
// Threads: a CollisionMesh (the BVH, ~45 ms per 60k triangles) is immutable and shared; a
// PhysicsWorld is cheap and NOT thread-safe (Bullet's contact tests allocate from the
// dispatcher's pools): use one per thread over the same CollisionMesh.
#pragma once

#include "assets/scene.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace emnav::sim {

using Vec3 = Eigen::Vector3f;

struct AgentBody {
  float radius = 0.25f;
  float height = 1.6f;          // floor to the top of the capsule
  float camera_height = 1.5f;   // floor to the camera
  float max_step = 0.25f;       // highest step it climbs (and deepest it steps down)
  float max_slope_deg = 35.0f;  // steepest walkable floor
  float sample_step = 0.1f;     // spacing of the checks along a straight move (< 2 * radius)
};

// The Bullet side of a scene: a btBvhTriangleMeshShape over a copy of the triangles.
// Triangles of objects whose category is in `passable` are left out: doors are modelled
// closed in most meshes (IFC, CAD exports) but the agent opens them.
class CollisionMesh {
 public:
  explicit CollisionMesh(const assets::Scene& scene, const std::vector<std::string>& passable = {"door"});
  ~CollisionMesh();
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;
  const assets::Aabb& bounds() const { return bounds_; }
  std::size_t triangleCount() const { return triangle_count_; }

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
  assets::Aabb bounds_;
  std::size_t triangle_count_ = 0;
};

using CollisionMeshPtr = std::shared_ptr<const CollisionMesh>;

struct RayHit {
  Vec3 point;
  Vec3 normal;  // unit, facing the ray's origin
  float fraction = 1.0f;
};

class PhysicsWorld {
 public:
  PhysicsWorld(CollisionMeshPtr mesh, AgentBody body = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const AgentBody& body() const { return body_; }
  const CollisionMeshPtr& mesh() const { return mesh_; }

  // Does the capsule standing on floor point p (raised by max_step) touch nothing?
  // `inflate` grows the radius (for clearance margins).
  bool fits(const Vec3& floor_point, float inflate = 0.0f) const;
  // The walkable floor under p: a downward ray from p over `max_drop` metres whose hit
  // slope is at most max_slope. nullopt when there is none (a gap, a steep face).
  std::optional<Vec3> floorBelow(const Vec3& p, float max_drop = 2.0f) const;
  // Can the agent walk in a straight line (in xy) from floor point a to floor point b?
  // Checks the capsule every sample_step, following the floor from a: each floor change is
  // at most max_step (steps up and down), the floor is walkable, never missing (no gaps,
  // no falling off a ledge), and the walk ends on b's floor (within `z_tolerance`).
  bool canMoveStraight(const Vec3& a, const Vec3& b, float z_tolerance = 0.1f) const;
  // One short move (at most ~sample_step) of the agent standing on `from` to (x, y): the
  // capsule at the old floor height must fit there, the floor under it be walkable within
  // max_step up or down, and the capsule fit on it. Returns the new floor point.
  std::optional<Vec3> step(const Vec3& from, float x, float y) const;

  // First hit along the segment from -> to.
  std::optional<RayHit> ray(const Vec3& from, const Vec3& to) const;
  // The horizontal unit normals of the surfaces the capsule on floor point p (radius +
  // inflate) touches, summed and normalised (pushes the capsule away); zero when it touches
  // nothing. Used for sliding along walls.
  Vec3 contactNormal(const Vec3& floor_point, float inflate) const;
  // Counts queries, for benchmarks.
  std::size_t contactTests() const { return contact_tests_; }

 private:
  void placeAgent(const Vec3& floor_point, float inflate) const;
  struct Impl;
  CollisionMeshPtr mesh_;
  AgentBody body_;
  float min_normal_z_;
  std::unique_ptr<Impl> impl_;
  mutable std::size_t contact_tests_ = 0;
};

}  // namespace emnav::sim
