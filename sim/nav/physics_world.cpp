#include "sim/nav/physics_world.h"

#include "assets/core/error.h"

#include <btBulletCollisionCommon.h>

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
    return 0;
  }
};

}  // namespace

struct CollisionMesh::Impl {
  std::vector<float> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

CollisionMesh::CollisionMesh(const assets::Scene& scene, const std::vector<std::string>& passable)
    : impl_(std::make_unique<Impl>()) {
  std::vector<bool> skip_category(scene.categories.size(), false);
  for (const auto& name : passable) {
    const int c = scene.categoryId(name);
    if (c > 0) skip_category[std::size_t(c)] = true;
  }
  if (scene.triangles.empty()) throw Error(scene.source, "scene has no triangles to collide with");
  impl_->vertices.reserve(scene.positions.size() * 3);
  for (const auto& p : scene.positions) {
    impl_->vertices.insert(impl_->vertices.end(), {p.x(), p.y(), p.z()});
    bounds_.extend(p);
  }
  impl_->indices.reserve(scene.triangles.size() * 3);
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const auto& t = scene.triangles[i];
    if (!scene.triangle_object.empty() && skip_category[std::size_t(scene.categoryOfTriangle(i))]) continue;
    // Degenerate triangles upset the BVH's quantisation and never block anything.
    const Vec3 n = (scene.positions[t[1]] - scene.positions[t[0]]).cross(scene.positions[t[2]] - scene.positions[t[0]]);
    if (n.squaredNorm() < 1e-16f) continue;
    impl_->indices.insert(impl_->indices.end(), {t[0], t[1], t[2]});
  }
  triangle_count_ = impl_->indices.size() / 3;
  if (triangle_count_ == 0) throw Error(scene.source, "scene has only degenerate triangles");
  btIndexedMesh m;
  m.m_numTriangles = int(triangle_count_);
  m.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(impl_->indices.data());
  m.m_triangleIndexStride = 3 * sizeof(int);
  m.m_numVertices = int(scene.positions.size());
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
  btCollisionObject agent;
};

PhysicsWorld::PhysicsWorld(CollisionMeshPtr mesh, AgentBody body)
    : mesh_(std::move(mesh)), body_(body), impl_(std::make_unique<Impl>()) {
  if (!mesh_) throw Error("PhysicsWorld: no collision mesh");
  if (body_.radius <= 0 || body_.height <= body_.max_step + 2 * body_.radius)
    throw Error("agent body: height must exceed max_step + 2 * radius, and radius be positive");
  if (body_.sample_step <= 0 || body_.sample_step >= 2 * body_.radius)
    throw Error("agent body: sample_step must be in (0, 2 * radius)");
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

Vec3 PhysicsWorld::contactNormal(const Vec3& p, float inflate) const {
  ++contact_tests_;
  placeAgent(p, inflate);
  NormalSum cb;
  cb.agent = &impl_->agent;
  cb.vertices = &mesh_->impl().vertices;
  cb.indices = &mesh_->impl().indices;
  cb.centre = impl_->agent.getWorldTransform().getOrigin();
  impl_->world.contactTest(&impl_->agent, cb);
  const Vec3 n = ev(cb.sum);
  return n.norm() > 1e-9f ? Vec3(n.normalized()) : Vec3::Zero();
}

std::optional<RayHit> PhysicsWorld::ray(const Vec3& from, const Vec3& to) const {
  btCollisionWorld::ClosestRayResultCallback cb(bt(from), bt(to));
  impl_->world.rayTest(bt(from), bt(to), cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit h;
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
  if (!fits(p)) return std::nullopt;
  // The floor within max_step up or down (the ray starts inside the free capsule).
  const float probe = body_.max_step + 0.01f;
  auto f = floorBelow(p + Vec3(0, 0, probe), 2.0f * probe);
  if (!f) return std::nullopt;
  if (std::abs(f->z() - from.z()) > 0.01f && !fits(*f)) return std::nullopt;
  return f;
}

bool PhysicsWorld::canMoveStraight(const Vec3& a, const Vec3& b, float z_tolerance) const {
  const Eigen::Vector2f d(b.x() - a.x(), b.y() - a.y());
  const float len = d.norm();
  const int n = std::max(1, int(std::ceil(len / body_.sample_step)));
  Vec3 cur = a;
  if (!fits(cur)) return false;
  for (int i = 1; i <= n; ++i) {
    const float t = float(i) / float(n);
    auto f = step(cur, a.x() + d.x() * t, a.y() + d.y() * t);
    if (!f) return false;
    cur = *f;
  }
  return std::abs(cur.z() - b.z()) <= z_tolerance;
}

}  // namespace emnav::sim
