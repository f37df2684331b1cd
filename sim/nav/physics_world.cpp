#include "sim/nav/physics_world.h"

#include "assets/core/error.h"
#include "assets/furniture_categories.h"
#include "sim/nav/stair_detection.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::sim {

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 ev(const btVector3& v) { return Vec3(float(v.x()), float(v.y()), float(v.z())); }

// Contacts deeper than this count as a collision; grazing contacts do not, so that a
// capsule exactly touching a wall (after sliding) still fits.
constexpr float kPenetrationTolerance = 1e-3f;

struct AnyPenetration : btCollisionWorld::ContactResultCallback {
  bool hit = false;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (cp.getDistance() < -kPenetrationTolerance) hit = true;
    return 0;
  }
};

// Sums the face normals of the triangles the capsule penetrates (not Bullet's contact
// normals, which bend at triangle edges and would make a head-on hit slide sideways),
// oriented towards the capsule and weighted by depth.
struct NormalSum : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* agent = nullptr;
  const std::vector<float>* vertices = nullptr;
  const std::vector<int>* indices = nullptr;
  btVector3 centre{0, 0, 0};
  btVector3 sum{0, 0, 0};
  btScalar deepest = 0;
  std::vector<std::pair<btVector3, btScalar>>* faces = nullptr;  // distinct normals (10 degrees), deepest
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int index0,
                           const btCollisionObjectWrapper*, int, int index1) override {
    if (cp.getDistance() >= 0) return 0;
    const bool agent_is_0 = w0->getCollisionObject() == agent;
    const int tri = agent_is_0 ? index1 : index0;
    btVector3 n;
    if (tri >= 0 && std::size_t(3 * tri + 2) < indices->size()) {
      auto v = [&](int k) {
        const int i = (*indices)[3 * tri + k];
        return btVector3((*vertices)[3 * i], (*vertices)[3 * i + 1], (*vertices)[3 * i + 2]);
      };
      n = (v(1) - v(0)).cross(v(2) - v(0));
      const btVector3 on_mesh = agent_is_0 ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA();
      if (n.dot(centre - on_mesh) < 0) n = -n;
    } else {
      // m_normalWorldOnB points from B towards A.
      n = agent_is_0 ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
    }
    n.setZ(0);
    if (n.length2() < 1e-12) return 0;
    sum += n.normalized() * (-cp.getDistance() + btScalar(1e-4));
    deepest = std::max(deepest, -cp.getDistance());
    if (faces) {
      const btVector3 u = n.normalized();
      auto same = std::find_if(faces->begin(), faces->end(), [&](const auto& f) { return f.first.dot(u) > 0.985; });
      if (same == faces->end())
        faces->emplace_back(u, -cp.getDistance());
      else
        same->second = std::max(same->second, -cp.getDistance());
    }
    return 0;
  }
};

// The closest hit and its triangle (the index into CollisionMesh::Impl's triangles).
struct TriangleRay : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  int triangle = -1;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normal_in_world) override {
    const btScalar f = ClosestRayResultCallback::addSingleResult(r, normal_in_world);
    if (r.m_hitFraction <= m_closestHitFraction && r.m_localShapeInfo) triangle = r.m_localShapeInfo->m_triangleIndex;
    return f;
  }
};

// Per category of the scene: what people do not stand on, furniture (beds, tables, the
// importers' generic "furniture"; rugs are floor), roofs and railings.
std::vector<bool> notFloorCategories(const assets::Scene& scene) {
  const auto& names = assets::furnitureCategoryNames();
  std::vector<bool> is(scene.categories.size(), false);
  for (std::size_t c = 0; c < scene.categories.size(); ++c) {
    const std::string& n = scene.categories[c];
    is[c] = n != "rug" && (n == "furniture" || n == "roof" || n == "railing" ||
                           std::find(names.begin(), names.end(), n) != names.end());
  }
  return is;
}

}  // namespace

struct CollisionMesh::Impl {
  std::vector<float> vertices;
  std::vector<int> indices;
  std::vector<bool> stairs;     // per triangle: part of an object of category "stairs"
  std::vector<bool> not_floor;  // per triangle: part of a piece of furniture (not a rug), a roof or a railing
  bool any_stairs = false;
  float schematic_rise = 0.0f;  // the drawn riser of named stairs drawn with too few steps (0: none)
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

CollisionMesh::CollisionMesh(const assets::Scene& scene, const std::vector<std::string>& passable, bool furniture_boxes)
    : impl_(std::make_unique<Impl>()) {
  std::vector<bool> skip_category(scene.categories.size(), false), boxed(scene.categories.size(), false);
  for (const auto& name : passable) {
    const int c = scene.categoryId(name);
    if (c > 0) skip_category[std::size_t(c)] = true;
  }
  if (furniture_boxes && !scene.triangle_object.empty())
    for (const auto& name : assets::furnitureCategoryNames()) {
      const int c = scene.categoryId(name);
      if (c > 0 && name != "rug") boxed[std::size_t(c)] = true;
    }
  if (scene.triangles.empty()) throw Error(scene.source, "scene has no triangles to collide with");
  impl_->vertices.reserve(scene.positions.size() * 3);
  for (const auto& p : scene.positions) {
    impl_->vertices.insert(impl_->vertices.end(), {p.x(), p.y(), p.z()});
    bounds_.extend(p);
  }
  impl_->indices.reserve(scene.triangles.size() * 3);
  const int stairs = scene.categoryId("stairs");
  const std::vector<bool> not_floor = notFloorCategories(scene);
  // A mesh that names no stairs gets those its geometry shows (stair_detection.h).
  bool named_stairs = false;
  for (std::size_t i = 0; i < scene.triangles.size() && stairs > 0 && !named_stairs; ++i)
    named_stairs = !scene.triangle_object.empty() && scene.categoryOfTriangle(i) == stairs;
  const std::vector<bool> found_stairs = named_stairs ? std::vector<bool>() : detectStairTreads(scene);
  if (named_stairs) impl_->schematic_rise = schematicStairRise(scene);
  std::vector<bool> box_object(scene.objects.size(), false);
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const auto& t = scene.triangles[i];
    if (!scene.triangle_object.empty() && skip_category[std::size_t(scene.categoryOfTriangle(i))]) continue;
    if (!scene.triangle_object.empty() && boxed[std::size_t(scene.categoryOfTriangle(i))]) {
      box_object[std::size_t(scene.triangle_object[i] - 1)] = true;
      continue;
    }
    // Degenerate triangles upset the BVH's quantisation and never block anything.
    const Vec3 n = (scene.positions[t[1]] - scene.positions[t[0]]).cross(scene.positions[t[2]] - scene.positions[t[0]]);
    if (n.squaredNorm() < 1e-16f) continue;
    impl_->indices.insert(impl_->indices.end(), {t[0], t[1], t[2]});
    impl_->stairs.push_back(named_stairs ? scene.categoryOfTriangle(i) == stairs : bool(found_stairs[i]));
    impl_->not_floor.push_back(!scene.triangle_object.empty() && not_floor[std::size_t(scene.categoryOfTriangle(i))]);
  }
  // The boxes: 8 corners after the scene's vertices, 12 triangles, no floor to stand on.
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    if (!box_object[o]) continue;
    const assets::Aabb& b = scene.objects[o].bounds;
    const int base = int(impl_->vertices.size() / 3);
    for (int k = 0; k < 8; ++k)
      impl_->vertices.insert(impl_->vertices.end(), {(k & 1) ? b.max.x() : b.min.x(), (k & 2) ? b.max.y() : b.min.y(),
                                                     (k & 4) ? b.max.z() : b.min.z()});
    static const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                     {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces) {
      impl_->indices.insert(impl_->indices.end(), {base + f[0], base + f[1], base + f[2]});
      impl_->stairs.push_back(false);
      impl_->not_floor.push_back(true);
    }
  }
  triangle_count_ = impl_->indices.size() / 3;
  impl_->any_stairs = std::find(impl_->stairs.begin(), impl_->stairs.end(), true) != impl_->stairs.end();
  if (triangle_count_ == 0) throw Error(scene.source, "scene has only degenerate triangles");
  btIndexedMesh m;
  m.m_numTriangles = int(triangle_count_);
  m.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(impl_->indices.data());
  m.m_triangleIndexStride = 3 * sizeof(int);
  m.m_numVertices = int(impl_->vertices.size() / 3);
  m.m_vertexBase = reinterpret_cast<const unsigned char*>(impl_->vertices.data());
  m.m_vertexStride = 3 * sizeof(float);
  m.m_indexType = PHY_INTEGER;
  m.m_vertexType = PHY_FLOAT;
  impl_->array = std::make_unique<btTriangleIndexVertexArray>();
  impl_->array->addIndexedMesh(m, PHY_INTEGER);
  impl_->shape = std::make_unique<btBvhTriangleMeshShape>(impl_->array.get(), true, true);
  impl_->shape->setMargin(0);
}

CollisionMesh::~CollisionMesh() = default;

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  btCollisionObject scene_object;
  // Capsules by inflation in 0.1 mm units; the agent object is never added to the world
  // (contactTest only needs the scene in the broadphase).
  std::map<int, std::unique_ptr<btCapsuleShapeZ>> capsules;
  std::unique_ptr<btCapsuleShapeZ> upper_body;  // the stair rule's, from stair_lift to stair_height
  float upper_centre = 0;                       // its centre above the foot
  btCollisionObject agent;
};

PhysicsWorld::PhysicsWorld(CollisionMeshPtr mesh, AgentBody body)
    : mesh_(std::move(mesh)), body_(body), impl_(std::make_unique<Impl>()) {
  if (!mesh_) throw Error("PhysicsWorld: no collision mesh");
  if (body_.radius <= 0 || body_.height <= body_.max_step + 2 * body_.radius)
    throw Error("agent body: height must exceed max_step + 2 * radius, and radius be positive");
  if (body_.sample_step <= 0 || body_.sample_step >= 2 * body_.radius)
    throw Error("agent body: sample_step must be in (0, 2 * radius)");
  if (body_.stair_lift > 0) {
    if (body_.stair_radius <= 0 || body_.foot_reach < 0 || body_.stair_height <= body_.stair_lift)
      throw Error("agent body: stair_radius must be positive, foot_reach >= 0 and stair_height above stair_lift");
    // Never wider or taller than the body; at least a sphere.
    const float r = std::min(body_.stair_radius, body_.radius);
    const float cyl = std::max(0.0f, std::min(body_.stair_height, body_.height) - body_.stair_lift - 2 * r);
    impl_->upper_body = std::make_unique<btCapsuleShapeZ>(r, cyl);
    impl_->upper_centre = body_.stair_lift + r + 0.5f * cyl;
  }
  min_normal_z_ = std::cos(body_.max_slope_deg * float(M_PI) / 180.0f);
  // Bullet's shape API is non-const, but queries do not modify the BVH.
  impl_->scene_object.setCollisionShape(const_cast<btBvhTriangleMeshShape*>(mesh_->impl().shape.get()));
  impl_->world.addCollisionObject(&impl_->scene_object);
  impl_->world.updateAabbs();
}

PhysicsWorld::~PhysicsWorld() { impl_->world.removeCollisionObject(&impl_->scene_object); }

namespace {

btCapsuleShapeZ* capsuleFor(std::map<int, std::unique_ptr<btCapsuleShapeZ>>& cache, const AgentBody& b, float inflate) {
  const int key = int(std::lround(inflate * 1e4f));
  auto it = cache.find(key);
  if (it != cache.end()) return it->second.get();
  const float r = b.radius + inflate;
  // Total height from floor + max_step to the top; the cylinder part excludes both caps.
  const float cyl = std::max(0.0f, b.height - b.max_step - 2.0f * r);
  auto shape = std::make_unique<btCapsuleShapeZ>(r, cyl);
  auto* raw = shape.get();
  cache.emplace(key, std::move(shape));
  return raw;
}

}  // namespace

// Puts the agent's capsule (raised by max_step above the floor point p) where contact tests see it.
void PhysicsWorld::placeAgent(const Vec3& p, float inflate) const {
  auto* shape = capsuleFor(impl_->capsules, body_, inflate);
  const float centre = body_.max_step + 0.5f * (body_.height - body_.max_step);
  btTransform t;
  t.setIdentity();
  t.setOrigin(bt(p + Vec3(0, 0, centre)));
  impl_->agent.setCollisionShape(shape);
  impl_->agent.setWorldTransform(t);
}

bool PhysicsWorld::fits(const Vec3& p, float inflate) const {
  ++contact_tests_;
  placeAgent(p, inflate);
  AnyPenetration cb;
  impl_->world.contactTest(&impl_->agent, cb);
  return !cb.hit;
}

bool PhysicsWorld::upperBodyFits(const Vec3& p) const {
  ++contact_tests_;
  btTransform t;
  t.setIdentity();
  t.setOrigin(bt(p + Vec3(0, 0, impl_->upper_centre)));
  impl_->agent.setCollisionShape(impl_->upper_body.get());
  impl_->agent.setWorldTransform(t);
  AnyPenetration cb;
  impl_->world.contactTest(&impl_->agent, cb);
  return !cb.hit;
}

namespace {
// Eight directions for the stair rule's probes around the body's centre.
constexpr float kRing[8][2] = {{1, 0},  {0.7071f, 0.7071f},   {0, 1},  {-0.7071f, 0.7071f},
                               {-1, 0}, {-0.7071f, -0.7071f}, {0, -1}, {0.7071f, -0.7071f}};
}  // namespace

bool PhysicsWorld::onStair(const Vec3& p) const {
  // A stair's tread (a walkable triangle of the scene's stairs) under the body or within two
  // radii of it, within a stair step of p's height (so the floor at a drawn flight's foot is on it).
  const float probe = stairRise() + 0.01f;
  const auto& stairs = mesh_->impl().stairs;
  auto tread = [&](const Vec3& q) {
    const btVector3 from = bt(q + Vec3(0, 0, probe)), to = bt(q - Vec3(0, 0, probe));
    TriangleRay cb(from, to);
    impl_->world.rayTest(from, to, cb);
    return cb.hasHit() && std::abs(float(cb.m_hitNormalWorld.z())) >= min_normal_z_ && cb.triangle >= 0 &&
           stairs[std::size_t(cb.triangle)];
  };
  if (tread(p)) return true;
  for (float r : {0.5f * body_.radius, body_.radius, 2.0f * body_.radius})
    for (const auto& d : kRing)
      if (tread(p + Vec3(r * d[0], r * d[1], 0))) return true;
  return false;
}

bool PhysicsWorld::fitsOnStair(const Vec3& p) const {
  return body_.stair_lift > 0 && mesh_->impl().any_stairs && onStair(p) && upperBodyFits(p);
}

std::optional<Vec3> PhysicsWorld::stairStep(const Vec3& from, float x, float y) const {
  if (body_.stair_lift <= 0 || !mesh_->impl().any_stairs) return std::nullopt;
  return stairStep(from, x, y, stairRise());
}

float PhysicsWorld::stairRise() const {
  // A stair drawn with fewer, higher steps than were built (stair_rules.h) is climbed at its
  // drawn riser: the foot looks that far for the tread ahead, up or down (looking only a body's
  // step, it found the tread behind and left the body out over the edge; other stairs are not
  // changed).
  return std::max(body_.max_step, mesh_->impl().schematic_rise);
}

std::optional<Vec3> PhysicsWorld::stairStep(const Vec3& from, float x, float y, float max_step) const {
  // The foot's supports: under the centre and at foot_reach around it, each within max_step
  // of the previous foot height.
  const float probe = max_step + 0.01f;
  const Vec3 c(x, y, from.z());
  std::vector<float> heights;
  auto support = [&](float dx, float dy) {
    auto f = floorBelow(c + Vec3(dx, dy, probe), 2.0f * probe);
    if (f) heights.push_back(f->z());
  };
  support(0, 0);
  const bool centre_supported = !heights.empty();
  if (body_.foot_reach > 0)
    for (const auto& d : kRing) support(body_.foot_reach * d[0], body_.foot_reach * d[1]);
  if (heights.empty()) return std::nullopt;
  // The foot goes where the body is headed: nearest the surface under the centre (else
  // nearest the current height), ties by the probe order, so the walk is deterministic.
  const float ref = centre_supported ? heights[0] : from.z();
  std::vector<std::size_t> order(heights.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(heights[a] - ref) < std::abs(heights[b] - ref);
  });
  // The body fits where the foot goes, and on the way there: moved at the old height, or
  // raised (lowered) first on the spot, so that a step down under a low edge is the step up
  // walked backwards.
  int moved_fits = -1;  // upperBodyFits(c), once asked
  for (std::size_t k : order) {
    const Vec3 f(x, y, heights[k]);
    if (!upperBodyFits(f)) continue;
    if (std::abs(f.z() - from.z()) > 0.01f) {
      if (moved_fits < 0) moved_fits = upperBodyFits(c);
      if (!moved_fits && !upperBodyFits(Vec3(from.x(), from.y(), f.z()))) continue;
    }
    if (onStair(f)) return f;
  }
  return std::nullopt;
}

Vec3 PhysicsWorld::contactNormal(const Vec3& p, float inflate, float* depth, std::vector<Contact>* faces) const {
  ++contact_tests_;
  placeAgent(p, inflate);
  std::vector<std::pair<btVector3, btScalar>> found;
  NormalSum cb;
  if (faces) cb.faces = &found;
  cb.agent = &impl_->agent;
  cb.vertices = &mesh_->impl().vertices;
  cb.indices = &mesh_->impl().indices;
  cb.centre = impl_->agent.getWorldTransform().getOrigin();
  impl_->world.contactTest(&impl_->agent, cb);
  if (depth) *depth = float(cb.deepest);
  if (faces) {
    faces->clear();
    for (const auto& [n, d] : found) faces->push_back({ev(n), float(d)});
  }
  const Vec3 n = ev(cb.sum);
  return n.norm() > 1e-9f ? Vec3(n.normalized()) : Vec3::Zero();
}

std::optional<RayHit> PhysicsWorld::ray(const Vec3& from, const Vec3& to) const {
  TriangleRay cb(bt(from), bt(to));
  impl_->world.rayTest(bt(from), bt(to), cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit h;
  h.not_floor = cb.triangle >= 0 && mesh_->impl().not_floor[std::size_t(cb.triangle)];
  h.point = ev(cb.m_hitPointWorld);
  h.normal = ev(cb.m_hitNormalWorld).normalized();
  h.fraction = float(cb.m_closestHitFraction);
  // Bullet reports the triangle's normal; make it face the ray's origin.
  if (h.normal.dot(to - from) > 0) h.normal = -h.normal;
  return h;
}

std::optional<Vec3> PhysicsWorld::floorBelow(const Vec3& p, float max_drop) const {
  auto h = ray(p, p - Vec3(0, 0, max_drop));
  if (!h || h->normal.z() < min_normal_z_) return std::nullopt;
  return h->point;
}

std::optional<Vec3> PhysicsWorld::step(const Vec3& from, float x, float y) const {
  const Vec3 p(x, y, from.z());
  // The capsule at the previous floor height: a step higher than max_step blocks it here.
  if (fits(p)) {
    // The floor within max_step up or down (the ray starts inside the free capsule).
    const float probe = body_.max_step + 0.01f;
    auto f = floorBelow(p + Vec3(0, 0, probe), 2.0f * probe);
    if (f && (std::abs(f->z() - from.z()) <= 0.01f || fits(*f))) return f;
  }
  return stairStep(from, x, y);
}

bool PhysicsWorld::canMoveStraight(const Vec3& a, const Vec3& b, float z_tolerance) const {
  const Eigen::Vector2f d(b.x() - a.x(), b.y() - a.y());
  const float len = d.norm();
  const int n = std::max(1, int(std::ceil(len / body_.sample_step)));
  Vec3 cur = a;
  if (!fits(cur) && !fitsOnStair(cur)) return false;
  for (int i = 1; i <= n; ++i) {
    const float t = float(i) / float(n);
    auto f = step(cur, a.x() + d.x() * t, a.y() + d.y() * t);
    if (!f) return false;
    cur = *f;
  }
  return std::abs(cur.z() - b.z()) <= z_tolerance;
}

}  // namespace emnav::sim
