#include "render/light_bake.h"

#include "assets/core/error.h"
#include "render/embree_geometry.h"
#include "render/parallel.h"

#include <embree3/rtcore.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace emnav::render {
namespace {

constexpr float kEps = 1e-3f;  // ray origins off their surface, ends short of their target

// The same sample pattern for every vertex (no per-vertex randomness): neighbouring vertices
// then see light and shadow alike, and a surface's shading is smooth rather than speckled.
struct Patterns {
  std::vector<Vec3> hemisphere;  // cosine-weighted, z up (a Fibonacci spiral)
  std::vector<Vec3> sphere;      // unit sphere
  explicit Patterns(int ao_rays, int lamp_samples) {
    const float golden = float(M_PI) * (3.0f - std::sqrt(5.0f));
    for (int k = 0; k < ao_rays; ++k) {
      const float r2 = (float(k) + 0.5f) / float(ao_rays), r = std::sqrt(r2), phi = golden * float(k);
      hemisphere.push_back(Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - r2))));
    }
    for (int k = 0; k < lamp_samples; ++k) {
      const float z = 1.0f - 2.0f * (float(k) + 0.5f) / float(lamp_samples), r = std::sqrt(1 - z * z),
                  phi = golden * float(k);
      sphere.push_back(Vec3(r * std::cos(phi), r * std::sin(phi), z));
    }
  }
};

class Occlusion {
 public:
  explicit Occlusion(const assets::Scene& s) {
    device_ = rtcNewDevice("threads=1");
    if (!device_) throw Error("light bake", "cannot create an Embree device");
    scene_ = rtcNewScene(device_);
    attachTriangles(device_, scene_, s);
    rtcCommitScene(scene_);
  }
  ~Occlusion() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  Occlusion(const Occlusion&) = delete;
  Occlusion& operator=(const Occlusion&) = delete;

  // Is anything between o and o + t d for t in (kEps, tfar)? d need not be unit length.
  bool blocked(const Vec3& o, const Vec3& d, float tfar) const {
    if (!(tfar > kEps)) return false;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = o.x(), r.org_y = o.y(), r.org_z = o.z();
    r.dir_x = d.x(), r.dir_y = d.y(), r.dir_z = d.z();
    r.tnear = kEps, r.tfar = tfar, r.time = 0, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
    rtcOccluded1(scene_, &ctx, &r);
    return r.tfar < 0;  // Embree sets tfar to -inf on a hit
  }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// One place to light: a position and its surface normal.
struct Sample {
  Vec3 p, n;
};

Vec3 irradiance(const Sample& s, const LightRig& rig, const BakeOptions& o, const Occlusion& occ, const Patterns& pat) {
  const Vec3 origin = s.p + kEps * s.n;
  // Ambient, times the share of cosine-weighted directions free to ao_radius.
  Vec3 t1 = std::abs(s.n.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
  t1 = (t1 - s.n * s.n.dot(t1)).normalized();
  const Vec3 t2 = s.n.cross(t1);
  int open = 0;
  for (const Vec3& h : pat.hemisphere) open += !occ.blocked(origin, h.x() * t1 + h.y() * t2 + h.z() * s.n, o.ao_radius);
  Vec3 e = rig.ambient * (pat.hemisphere.empty() ? 1.0f : float(open) / float(pat.hemisphere.size()));
  for (const LampLight& L : rig.lamps) {
    if ((L.position - s.p).squaredNorm() > L.reach * L.reach) continue;
    float sum = 0;
    for (const Vec3& u : pat.sphere) {
      const Vec3 q = L.position + L.radius * u;
      const Vec3 l = q - origin;
      const float d = l.norm(), c = s.n.dot(l) / d;
      if (c <= 0 || occ.blocked(origin, l / d, d - kEps)) continue;
      sum += c / std::max(d * d, 0.09f);
    }
    e += L.color * (L.power * sum / float(std::max<std::size_t>(1, pat.sphere.size())));
  }
  const int side = std::max(1, int(std::lround(std::sqrt(float(std::max(1, o.window_samples))))));
  for (const WindowLight& W : rig.windows) {
    const Vec3 centre = W.origin + 0.5f * (W.u + W.v);
    if ((centre - s.p).norm() - 0.5f * (W.u + W.v).norm() > W.reach) continue;
    if (W.normal.dot(s.p - centre) <= 0) continue;  // behind the window
    const float area = W.u.cross(W.v).norm() / float(side * side);
    Vec3 sum = Vec3::Zero();
    for (int a = 0; a < side; ++a)
      for (int b = 0; b < side; ++b) {
        const Vec3 q = W.origin + (float(a) + 0.5f) / float(side) * W.u + (float(b) + 0.5f) / float(side) * W.v;
        const Vec3 l = q - origin;
        const float d = l.norm(), cp = s.n.dot(l) / d, cw = -W.normal.dot(l) / d;
        if (cp <= 0 || cw <= 0 || occ.blocked(origin, l / d, d - 2 * kEps)) continue;
        sum += W.radiance * (area * cp * cw / std::max(d * d, 0.04f));
      }
    e += sum;
  }
  return e;
}

}  // namespace

void bakeLight(assets::Scene& scene, const LightRig& rig, const BakeOptions& o) {
  const std::size_t nv = scene.positions.size();
  if (scene.normals.size() != nv) throw Error("light bake", scene.source + ": normals and positions differ in count");
  // Vertices at one place with one normal are lit once (a subdivided wall's grid, flat-shaded faces).
  // A vertex is lit from 1 cm inside one of its triangles: at a corner, the walls that meet
  // there pass through the vertex itself, and rays from it would slip through them.
  std::vector<Vec3> inside(scene.positions);
  std::vector<bool> moved(nv, false);
  for (const auto& t : scene.triangles) {
    const Vec3 c =
        (scene.positions[std::size_t(t[0])] + scene.positions[std::size_t(t[1])] + scene.positions[std::size_t(t[2])]) /
        3.0f;
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = std::size_t(t[k]);
      if (moved[v]) continue;
      const Vec3 d = c - scene.positions[v];
      const float len = d.norm();
      if (len > 0) inside[v] += std::min(0.01f, 0.5f * len) * d / len;
      moved[v] = true;
    }
  }
  std::map<std::array<std::int64_t, 6>, std::size_t> where;
  std::vector<Sample> samples;
  std::vector<std::size_t> sample_of(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3 &p = inside[i], &n = scene.normals[i];
    const Vec3& at = scene.positions[i];
    const std::array<std::int64_t, 6> key = {std::llround(at.x() * 1e4), std::llround(at.y() * 1e4),
                                             std::llround(at.z() * 1e4), std::llround(n.x() * 1e3),
                                             std::llround(n.y() * 1e3),  std::llround(n.z() * 1e3)};
    auto [it, fresh] = where.emplace(key, samples.size());
    if (fresh) samples.push_back({p, n});
    sample_of[i] = it->second;
  }
  const Occlusion occ(scene);
  const Patterns pat(std::max(0, o.ao_rays), std::max(1, o.lamp_samples));
  std::vector<Vec3> value(samples.size());
  parallelFor(
      samples.size(), std::max(1, o.threads),
      [&](std::size_t i, int) {
        const ScopedFtz ftz;  // per sample: the calling thread, one of the workers, keeps its own mode
        const Vec3 e = irradiance(samples[i], rig, o, occ, pat);
        for (int c = 0; c < 3; ++c) value[i][c] = 1.0f - std::exp(-o.exposure * std::max(0.0f, e[c]));
      },
      64);
  scene.light.resize(nv);
  for (std::size_t i = 0; i < nv; ++i) scene.light[i] = value[sample_of[i]];
  // Glowing objects show their own light.
  const std::map<int, Vec3> by_material(rig.emissive.begin(), rig.emissive.end()),
      by_object(rig.emissive_objects.begin(), rig.emissive_objects.end());
  if (by_material.empty() && by_object.empty()) return;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const Vec3* glow = nullptr;
    if (const auto m = by_material.find(scene.triangle_material[t]); m != by_material.end())
      glow = &m->second;
    else if (const auto o = by_object.find(scene.triangle_object[t]); o != by_object.end())
      glow = &o->second;
    if (!glow) continue;
    for (int k = 0; k < 3; ++k) scene.light[std::size_t(scene.triangles[t][k])] = *glow;
  }
}

}  // namespace emnav::render
