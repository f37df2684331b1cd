#include "render/embree_renderer.h"

#include "assets/error.h"
#include "render/parallel.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace emnav::render {
namespace {

using assets::Scene;

struct alignas(64) Packet {
  RTCRayHit16 rh;
};

// Bilinear, wrapping, top row first; returns 0..1 RGB.
Vec3 sampleTexture(const assets::Texture& t, float u, float v) {
  const float x = (u - std::floor(u)) * float(t.width) - 0.5f;
  const float y = (1.0f - (v - std::floor(v))) * float(t.height) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int xi, int yi) {
    xi = ((xi % t.width) + t.width) % t.width;
    yi = ((yi % t.height) + t.height) % t.height;
    const std::uint8_t* p = t.texels.data() + (std::size_t(yi) * t.width + xi) * t.channels;
    return Vec3(p[0], p[1], p[2]) * (1.0f / 255.0f);
  };
  return (texel(x0, y0) * (1 - fx) + texel(x0 + 1, y0) * fx) * (1 - fy) +
         (texel(x0, y0 + 1) * (1 - fx) + texel(x0 + 1, y0 + 1) * fx) * fy;
}

class EmbreeRenderer final : public Renderer {
 public:
  EmbreeRenderer(assets::ScenePtr scene, int threads) : scene_(std::move(scene)), threads_(threads) {
    if (threads_ <= 0) threads_ = std::max(1u, std::thread::hardware_concurrency());
    device_ = rtcNewDevice(("threads=" + std::to_string(threads_)).c_str());
    if (!device_) throw Error("embree", "cannot create an Embree device");
    rtc_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(rtc_, RTC_BUILD_QUALITY_MEDIUM);
    const Scene& s = *scene_;
    if (!s.triangles.empty()) {
      RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), s.positions.size()));
      for (std::size_t i = 0; i < s.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) v[3 * i + k] = s.positions[i][k];
      auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), s.triangles.size()));
      for (std::size_t i = 0; i < s.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) idx[3 * i + k] = unsigned(s.triangles[i][k]);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(rtc_, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(rtc_);
    // Per-triangle shading inputs, precomputed once (the hot loop only looks them up).
    normal_.resize(s.triangles.size());
    albedo_.resize(s.triangles.size());
    texture_.resize(s.triangles.size());
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
      normal_[i] = s.faceNormal(i);
      const auto& m = s.materials[std::size_t(s.triangle_material[i])];
      albedo_[i] = m.diffuse;
      texture_[i] = m.texture;
    }
  }
  ~EmbreeRenderer() override {
    rtcReleaseScene(rtc_);
    rtcReleaseDevice(device_);
  }

  std::string name() const override { return "embree"; }
  const Scene& scene() const override { return *scene_; }

  void render(const CameraPose& pose, const Intrinsics& k, const RenderOptions& opt, Frame& out) const override {
    std::vector<Frame> frames(1);
    renderViews({pose}, k, opt, frames);
    out = std::move(frames[0]);
  }

  void renderViews(const std::vector<CameraPose>& poses, const Intrinsics& k, const RenderOptions& opt,
                   std::vector<Frame>& out) const override {
    out.resize(poses.size());
    for (auto& f : out) allocate(f, k, opt);
    const int tiles_x = (k.width + 3) / 4, tiles_y = (k.height + 3) / 4;
    const std::size_t per_view = std::size_t(tiles_x) * tiles_y;
    std::vector<CameraFrame> frames(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) frames[i] = CameraFrame::of(poses[i].heading, poses[i].elevation);
    parallelFor(
        per_view * poses.size(), threads_,
        [&](std::size_t job, int) {
          static thread_local bool ftz = [] {
            _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
            _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
            return true;
          }();
          (void)ftz;
          const std::size_t view = job / per_view, tile = job % per_view;
          traceTile(poses[view], frames[view], k, opt, int(tile % tiles_x) * 4, int(tile / tiles_x) * 4, out[view]);
        },
        16);
    if (opt.outputs & kSemantic)
      for (auto& f : out) resolveSemantics(*scene_, f);
  }

 private:
  static void allocate(Frame& f, const Intrinsics& k, const RenderOptions& opt) {
    f = Frame();
    if (opt.outputs & kRGB) f.rgb = ImageRGB(k.width, k.height, 3, 0);
    if (opt.outputs & kDepth) f.depth = ImageF(k.width, k.height, 1, 0.0f);
    if (opt.outputs & kSemantic) f.triangle = ImageI(k.width, k.height, 1, 0);
  }

  void traceTile(const CameraPose& pose, const CameraFrame& cf, const Intrinsics& k, const RenderOptions& opt, int x0,
                 int y0, Frame& out) const {
    Packet p;
    RTCRayHit16& rh = p.rh;
    alignas(64) int valid[16];
    for (int i = 0; i < 16; ++i) {
      const int x = x0 + (i & 3), y = y0 + (i >> 2);
      valid[i] = (x < k.width && y < k.height) ? -1 : 0;
      const Vec3 d = pixelRay(cf, k, float(x) + 0.5f, float(y) + 0.5f);
      rh.ray.org_x[i] = pose.position.x();
      rh.ray.org_y[i] = pose.position.y();
      rh.ray.org_z[i] = pose.position.z();
      rh.ray.dir_x[i] = d.x();
      rh.ray.dir_y[i] = d.y();
      rh.ray.dir_z[i] = d.z();
      rh.ray.tnear[i] = 0.0f;
      rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
      rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = 0xFFFFFFFFu;
      rh.ray.id[i] = unsigned(i);
      rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect16(valid, rtc_, &ctx, &rh);
    for (int i = 0; i < 16; ++i) {
      if (!valid[i]) continue;
      const int x = x0 + (i & 3), y = y0 + (i >> 2);
      if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
      const unsigned tri = rh.hit.primID[i];
      if (opt.outputs & kDepth) out.depth.at(x, y) = rh.ray.tfar[i];
      if (opt.outputs & kSemantic) out.triangle.at(x, y) = int(tri) + 1;
      if (opt.outputs & kRGB) {
        const Vec3 d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
        const float lambert = std::abs(normal_[tri].dot(d)) / d.norm();
        Vec3 albedo = albedo_[tri];
        const int tex = texture_[tri];
        if (opt.textures && tex >= 0) {
          const auto& t = scene_->triangles[tri];
          const float u = rh.hit.u[i], v = rh.hit.v[i];
          const assets::Vec2 uv =
              (1 - u - v) * scene_->uvs[std::size_t(t[0])] + u * scene_->uvs[std::size_t(t[1])] + v * scene_->uvs[std::size_t(t[2])];
          albedo = albedo.cwiseProduct(sampleTexture(scene_->textures[std::size_t(tex)], uv.x(), uv.y()));
        }
        const Vec3 c = albedo * (kAmbient + (1.0f - kAmbient) * lambert) * 255.0f;
        std::uint8_t* px = out.rgb.pixel(x, y);
        for (int ch = 0; ch < 3; ++ch) px[ch] = std::uint8_t(std::clamp(c[ch] + 0.5f, 0.0f, 255.0f));
      }
    }
  }

  assets::ScenePtr scene_;
  int threads_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_ = nullptr;
  std::vector<Vec3> normal_;
  std::vector<Vec3> albedo_;
  std::vector<int> texture_;
};

}  // namespace

std::unique_ptr<Renderer> makeEmbreeRenderer(assets::ScenePtr scene, int threads) {
  if (!scene) throw Error("embree", "no scene");
  return std::make_unique<EmbreeRenderer>(std::move(scene), threads);
}

}  // namespace emnav::render
