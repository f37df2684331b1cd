// The scene as a Bullet collision world (static triangle mesh BVH) and the agent as a capsule.
//
// Positions passed to the queries are *floor points*: where the agent's feet touch the floor.
// The capsule stands on a floor point raised by `max_step` (so steps and thresholds lower
// than that never block it) and reaches up to `height`.
//
// Stairs, as a person climbs them. On a narrow or winding stair the capsule touches the
// treads two risers up, a nosing or a slab edge, and fits almost nowhere: on the FZK-Haus's
// spiral (15 risers of 0.177 m, wedge treads 0.14 m deep on the walking line, treads 1-6
// under the upper slab, whose edge is 1.44 m above tread 6 and beside tread 7 at 1.26 m) and
// on Sweet Home 3D's staircases (0.218 m risers on 0.22 m treads with nosings). A person
// still climbs them: a foot on the tread, the legs lifted over the treads ahead, the upper
// body turned, leaning and stooping. Where the ordinary capsule does not fit, a spot or a
// step is still valid when
//   - it is on a stair: a walkable triangle of the scene's stairs (objects of category
//     "stairs": IfcStair, node names stair*) lies under the body or within two radii of it,
//     within max_step of the foot. Geometry alone cannot tell: a generated bed's frame, slats
//     and mattress make three 0.12-0.24 m rises in a row, like a flight;
//   - the foot has support: a walkable surface under the body's centre or within foot_reach
//     of it (over a gap narrower than that, e.g. between a top tread and the landing), at
//     most max_step from the previous foot height (one riser per sample_step); the foot
//     takes the support nearest the height under the body's centre whose body fits;
//   - the upper body fits: a capsule of stair_radius (a torso's half depth) from stair_lift
//     above the foot (knee height: the treads ahead reach into the legs' space) to
//     stair_height (stooping under a low edge), where the foot goes and on the way there
//     (moved at the old height, or raised or lowered on the spot first, so a step down is
//     the step up walked backwards). The graph builder's spots still need `height` clear
//     above them, so nodes stand where the camera fits.
// stair_lift = 0 turns the rule off. Scenes without stairs objects never use it: the graphs
// of the generated single-storey houses are byte-identical with and without it.
//
// Threads: a CollisionMesh (the BVH, ~45 ms per 60k triangles) is immutable and shared; a
// PhysicsWorld is cheap and NOT thread-safe (Bullet's contact tests allocate from the
// dispatcher's pools): use one per thread over the same CollisionMesh.
#pragma once

#include "assets/core/config_fields.h"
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
  // The stair rule (above); defaults from a person's stride on real stairs.
  float stair_lift = 0.5f;     // the upper body's check starts this far above the foot (0: no stair rule)
  float stair_radius = 0.13f;  // ... with this radius (half a torso's depth)
  float stair_height = 1.4f;   // ... and ends this far above it (stooping)
  float foot_reach = 0.15f;    // the foot's support may lie this far from the body's centre (half a foot)
};

// AgentBody's fields, once (assets/core/config_fields.h): the JSON key (house.json's
// graph_settings "agent", the graph sidecar's params), the `emnav graph` flag where it has one,
// and the values each admits.
template <class V>
void visitFields(V& v, AgentBody& b) {
  v("radius", b.radius, Flag("--radius", "agent radius (m)").range(0.05, 1.0));
  v("height", b.height, Flag::jsonOnly().range(0.3, 3.0));
  v("camera_height", b.camera_height, Flag::jsonOnly().range(0.1, 3.0));
  v("max_step", b.max_step, Flag("--max-step", "highest step the agent climbs (m)").range(0.0, 0.5));
  v("max_slope_deg", b.max_slope_deg, Flag::jsonOnly().range(0.0, 89.0));
  v("sample_step", b.sample_step, Flag::jsonOnly().above(0.0).atMost(0.5));
  v("stair_lift", b.stair_lift, Flag::jsonOnly().range(0.0, 2.0));
  v("stair_radius", b.stair_radius, Flag::jsonOnly().positive());
  v("stair_height", b.stair_height, Flag::jsonOnly().positive());
  v("foot_reach", b.foot_reach, Flag::jsonOnly().nonNegative());
}
// Missing keys keep their values; unknown keys and bad values throw emnav::Error naming `where`.
inline void fromJson(const nlohmann::json& j, const std::string& where, AgentBody& b) { readFields(j, where, b); }

// The Bullet side of a scene: a btBvhTriangleMeshShape over a copy of the triangles.
// Triangles of objects whose category is in `passable` are left out: doors are modelled
// closed in most meshes (IFC, CAD exports) but the agent opens them. With `furniture_boxes`,
// each piece of furniture (rugs aside) collides as its bounding box (GraphBuilderConfig).
class CollisionMesh {
 public:
  explicit CollisionMesh(const assets::Scene& scene, const std::vector<std::string>& passable = {"door"},
                         bool furniture_boxes = false);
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
  bool not_floor = false;  // the triangle is a piece of furniture's (not a rug's), a roof's or a railing's: no floor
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
  // The stair rule's spot test (see the top of this file): for a floor point where fits() is
  // false, is it a stair spot the upper body fits over? False when the rule is off.
  bool fitsOnStair(const Vec3& floor_point) const;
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
  // max_step up or down, and the capsule fit on it. Returns the new floor point. Where that
  // fails, the stair rule's step: a foot support within foot_reach and max_step, the upper
  // body fitting; the returned point is (x, y) at the foot's height.
  std::optional<Vec3> step(const Vec3& from, float x, float y) const;

  // First hit along the segment from -> to.
  std::optional<RayHit> ray(const Vec3& from, const Vec3& to) const;
  // The horizontal unit normals of the surfaces the capsule on floor point p (radius +
  // inflate) touches, summed and normalised (pushes the capsule away); zero when it touches
  // nothing. Used for sliding along walls. `depth`, when given, gets the deepest penetration (m);
  // `faces` the distinct horizontal normals touched (within 10 degrees), each with its depth.
  struct Contact {
    Vec3 normal;
    float depth;
  };
  Vec3 contactNormal(const Vec3& floor_point, float inflate, float* depth = nullptr,
                     std::vector<Contact>* faces = nullptr) const;
  // Counts queries, for benchmarks.
  std::size_t contactTests() const { return contact_tests_; }

 private:
  void placeAgent(const Vec3& floor_point, float inflate) const;
  bool upperBodyFits(const Vec3& foot_at_centre) const;
  bool onStair(const Vec3& floor_point) const;
  // The highest step the stair rule climbs: the body's max_step, or a drawn stair's riser.
  float stairRise() const;
  std::optional<Vec3> stairStep(const Vec3& from, float x, float y) const;
  std::optional<Vec3> stairStep(const Vec3& from, float x, float y, float max_step) const;
  struct Impl;
  CollisionMeshPtr mesh_;
  AgentBody body_;
  float min_normal_z_;
  std::unique_ptr<Impl> impl_;
  mutable std::size_t contact_tests_ = 0;
};

}  // namespace emnav::sim
