#include "render/embree_renderer.h"

#include "assets/core/error.h"
#include "render/embree_geometry.h"
#include "render/ray_tracer.h"
#include "render/thread_pool.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace emnav::render {
namespace {

using assets::Scene;

constexpr int kTile = 4;    // 4x4 pixels = one 16-ray packet
constexpr int kBlock = 16;  // 16x16 pixels = 16 packets = one unit of work (keeps BVH nodes hot)

void setFtzDaz() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

// Bilinear, wrapping, top row first; returns 0..1 RGB.
Vec3 sampleTexture(const assets::Texture& t, float u, float v) {
  const float x = (u - std::floor(u)) * float(t.width) - 0.5f;
  const float y = (1.0f - (v - std::floor(v))) * float(t.height) - 0.5f;
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const float fx = x - float(x0), fy = y - float(y0);
  auto texel = [&](int xi, int yi) -> Vec3 {  // -> Vec3: an Eigen expression would dangle
    xi = ((xi % t.width) + t.width) % t.width;
    yi = ((yi % t.height) + t.height) % t.height;
    const std::uint8_t* p = t.texels.data() + (std::size_t(yi) * t.width + xi) * t.channels;
    return Vec3(p[0], p[1], p[2]) * (1.0f / 255.0f);
  };
  return (texel(x0, y0) * (1 - fx) + texel(x0 + 1, y0) * fx) * (1 - fy) +
         (texel(x0, y0 + 1) * (1 - fx) + texel(x0 + 1, y0 + 1) * fx) * fy;
}

// Everything shading needs about a triangle, in one 48-byte record (one cache line per hit).
struct TriInfo {
  Vec3 normal;
  Vec3 albedo;  // diffuse, 0..1
  int texture;
  int object;
  int category;
  int region;
};

template <typename T>
void ensure(Image<T>& img, int w, int h, int c, bool wanted) {
  if (!wanted) {
    img = Image<T>();
    return;
  }
  if (img.width != w || img.height != h || img.channels != c || img.data.size() != std::size_t(w) * h * c)
    img = Image<T>(w, h, c);
}

void prepare(Frame& f, int w, int h, const RenderOptions& opt) {
  ensure(f.rgb, w, h, 3, opt.outputs & kRGB);
  ensure(f.depth, w, h, 1, opt.outputs & kDepth);
  const bool sem = opt.outputs & kSemantic;
  ensure(f.triangle, w, h, 1, sem);
  ensure(f.object, w, h, 1, sem);
  ensure(f.category, w, h, 1, sem);
  ensure(f.region, w, h, 1, sem);
}

// The pinhole rays of one view: forward + sx * right + sy * up, with a unit forward
// component so that t is the z-depth (same formula as camera.h's pixelRay).
struct ViewRays {
  Vec3 org, fwd, right, up;
  float ax, bx, ay, by;  // sx = ax * px + bx, sy = ay * py + by (pixel centres)
  ViewRays(const CameraPose& pose, const Intrinsics& k) {
    const CameraFrame f = CameraFrame::of(pose.heading, pose.elevation);
    org = pose.position, fwd = f.forward, right = f.right, up = f.up;
    const float ty = std::tan(k.vfov * 0.5f), tx = ty * float(k.width) / float(k.height);
    ax = 2.0f * tx / float(k.width), bx = -tx + 0.5f * ax;
    ay = -2.0f * ty / float(k.height), by = ty + 0.5f * ay;
  }
  void operator()(int x, int y, Vec3& o, Vec3& d) const {
    o = org;
    d = fwd + (ax * float(x) + bx) * right + (ay * float(y) + by) * up;
  }
};

struct ArrayRays {
  const RayImage* r;
  void operator()(int x, int y, Vec3& o, Vec3& d) const {
    const std::size_t i = std::size_t(y) * r->width + x;
    o = r->origins.size() == 1 ? r->origins[0] : r->origins[i];
    d = r->directions[i];
  }
};

struct EquirectRays {
  Vec3 org;
  int w, h;
  void operator()(int x, int y, Vec3& o, Vec3& d) const {
    o = org;
    d = equirectDirection(w, h, float(x) + 0.5f, float(y) + 0.5f);
  }
};

// Fills one 16-ray packet for the 4x4 tile at (x0, y0); returns the number of valid rays.
template <typename Gen>
int fillPacket(const Gen& gen, int x0, int y0, int w, int h, RTCRayHit16& rh, int* valid) {
  int n = 0;
  for (int i = 0; i < 16; ++i) {
    int x = x0 + (i & 3), y = y0 + (i >> 2);
    const bool in = x < w && y < h;
    valid[i] = in ? -1 : 0;
    n += in;
    if (!in) x = std::min(x, w - 1), y = std::min(y, h - 1);  // keep inactive lanes sane
    Vec3 o, d;
    gen(x, y, o, d);
    rh.ray.org_x[i] = o.x();
    rh.ray.org_y[i] = o.y();
    rh.ray.org_z[i] = o.z();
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
  return n;
}

class EmbreeRenderer final : public Renderer, public RayTracer {
 public:
  EmbreeRenderer(assets::ScenePtr scene, int threads) : scene_(std::move(scene)) {
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    pool_ = std::make_unique<ThreadPool>(threads, setFtzDaz);
    device_ = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
    if (!device_) throw Error("embree", "cannot create an Embree device");
    rtc_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(rtc_, RTC_BUILD_QUALITY_MEDIUM);
    const Scene& s = *scene_;
    attachTriangles(device_, rtc_, s);
    {
      ScopedFtz ftz;
      rtcCommitScene(rtc_);
    }
    // Per-triangle shading and semantic inputs, precomputed once: the hot loop only looks up.
    tri_.resize(s.triangles.size());
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
      const auto& m = s.materials[std::size_t(s.triangle_material[i])];
      tri_[i] = TriInfo{s.faceNormal(i),         m.diffuse,           m.texture, s.triangle_object[i],
                        s.categoryOfTriangle(i), s.triangle_region[i]};
    }
  }
  ~EmbreeRenderer() override {
    rtcReleaseScene(rtc_);
    rtcReleaseDevice(device_);
  }

  std::string name() const override { return "embree"; }
  const Scene& scene() const override { return *scene_; }
  const RayTracer* rayTracer() const override { return this; }
  RTCScene rtcScene() const { return rtc_; }

  void render(const CameraPose& pose, const Intrinsics& k, const RenderOptions& opt, Frame& out) const override {
    ScopedFtz ftz;
    prepare(out, k.width, k.height, opt);
    const ViewRays gen(pose, k);
    const int bx = (k.width + kBlock - 1) / kBlock, by = (k.height + kBlock - 1) / kBlock;
    pool_->parallelFor(std::size_t(bx) * by, [&](std::size_t b, int) {
      traceBlock(gen, int(b % bx) * kBlock, int(b / bx) * kBlock, k.width, k.height, opt, out);
    });
  }

  void renderViews(const std::vector<CameraPose>& poses, const Intrinsics& k, const RenderOptions& opt,
                   std::vector<Frame>& out) const override {
    ScopedFtz ftz;
    out.resize(poses.size());
    // Buffers first (in parallel: page faults of fresh memory are expensive), then blocks.
    pool_->parallelFor(poses.size(), [&](std::size_t v, int) { prepare(out[v], k.width, k.height, opt); });
    std::vector<ViewRays> gens;
    gens.reserve(poses.size());
    for (const auto& p : poses) gens.emplace_back(p, k);
    const int bx = (k.width + kBlock - 1) / kBlock, by = (k.height + kBlock - 1) / kBlock;
    const std::size_t per_view = std::size_t(bx) * by;
    pool_->parallelFor(per_view * poses.size(), [&](std::size_t job, int) {
      const std::size_t v = job / per_view, b = job % per_view;
      traceBlock(gens[v], int(b % bx) * kBlock, int(b / bx) * kBlock, k.width, k.height, opt, out[v]);
    });
  }

  void renderRays(const RayImage& rays, const RenderOptions& opt, Frame& out) const override {
    const std::size_t n = std::size_t(std::max(0, rays.width)) * std::max(0, rays.height);
    if (rays.width <= 0 || rays.height <= 0 || rays.directions.size() != n ||
        (rays.origins.size() != 1 && rays.origins.size() != n))
      throw Error("renderRays", "a " + std::to_string(rays.width) + "x" + std::to_string(rays.height) +
                                    " ray image needs that many directions and one or that many origins");
    traceImage(ArrayRays{&rays}, rays.width, rays.height, opt, out);
  }

  Frame renderEquirect(const Vec3& position, int width, int height, const RenderOptions& opt) const override {
    if (width <= 0 || height <= 0) throw Error("renderEquirect", "size must be positive");
    Frame f;
    traceImage(EquirectRays{position, width, height}, width, height, opt, f);
    return f;
  }

  template <typename Gen>
  void traceImage(const Gen& gen, int w, int h, const RenderOptions& opt, Frame& out) const {
    ScopedFtz ftz;
    prepare(out, w, h, opt);
    const int bx = (w + kBlock - 1) / kBlock, by = (h + kBlock - 1) / kBlock;
    pool_->parallelFor(std::size_t(bx) * by, [&](std::size_t b, int) {
      traceBlock(gen, int(b % bx) * kBlock, int(b / bx) * kBlock, w, h, opt, out);
    });
  }

  struct alignas(64) Mask {
    int v[16];
  };
  template <typename Gen>
  void fillPackets(const Gen& gen, int w, int h, std::vector<RTCRayHit16>& packets, std::vector<Mask>& valid) const {
    for (int by = 0; by < h; by += kBlock)
      for (int bx = 0; bx < w; bx += kBlock)
        for (int ty = by; ty < std::min(h, by + kBlock); ty += kTile)
          for (int tx = bx; tx < std::min(w, bx + kBlock); tx += kTile) {
            packets.emplace_back();
            valid.emplace_back();
            fillPacket(gen, tx, ty, w, h, packets.back(), valid.back().v);
          }
  }

 private:
  template <typename Gen>
  void traceBlock(const Gen& gen, int bx0, int by0, int w, int h, const RenderOptions& opt, Frame& out) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    RTCRayHit16 rh;
    alignas(64) int valid[16];
    const int bx1 = std::min(w, bx0 + kBlock), by1 = std::min(h, by0 + kBlock);
    for (int y0 = by0; y0 < by1; y0 += kTile)
      for (int x0 = bx0; x0 < bx1; x0 += kTile) {
        fillPacket(gen, x0, y0, w, h, rh, valid);
        rtcIntersect16(valid, rtc_, &ctx, &rh);
        shadePacket(rh, valid, x0, y0, opt, out);
      }
  }

  void shadePacket(const RTCRayHit16& rh, const int* valid, int x0, int y0, const RenderOptions& opt,
                   Frame& out) const {
    const bool rgb = opt.outputs & kRGB, depth = opt.outputs & kDepth, sem = opt.outputs & kSemantic;
    const int w = depth ? out.depth.width : rgb ? out.rgb.width : out.triangle.width;
    for (int i = 0; i < 16; ++i) {
      if (!valid[i]) continue;
      const std::size_t px = std::size_t(y0 + (i >> 2)) * w + std::size_t(x0 + (i & 3));
      const bool hit = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      if (!hit) {
        if (depth) out.depth.data[px] = 0.0f;
        if (sem)
          out.triangle.data[px] = 0, out.object.data[px] = 0, out.category.data[px] = 0, out.region.data[px] = -1;
        if (rgb) std::memset(out.rgb.data.data() + 3 * px, 0, 3);
        continue;
      }
      const unsigned tri = rh.hit.primID[i];
      const TriInfo& t = tri_[tri];
      if (depth) out.depth.data[px] = rh.ray.tfar[i];
      if (sem) {
        out.triangle.data[px] = int(tri) + 1;
        out.object.data[px] = t.object;
        out.category.data[px] = t.category;
        out.region.data[px] = t.region;
      }
      if (rgb) {
        const auto& tv = scene_->triangles[tri];
        const float u = rh.hit.u[i], v = rh.hit.v[i];
        Vec3 albedo = t.albedo;
        if (opt.textures && t.texture >= 0) {
          const assets::Vec2 uv = (1 - u - v) * scene_->uvs[std::size_t(tv[0])] + u * scene_->uvs[std::size_t(tv[1])] +
                                  v * scene_->uvs[std::size_t(tv[2])];
          albedo = albedo.cwiseProduct(sampleTexture(scene_->textures[std::size_t(t.texture)], uv.x(), uv.y()));
        }
        Vec3 shade;
        if (!scene_->light.empty()) {  // baked light replaces the headlight
          const auto& L = scene_->light;
          shade =
              ((1 - u - v) * L[std::size_t(tv[0])] + u * L[std::size_t(tv[1])] + v * L[std::size_t(tv[2])]) * 255.0f;
        } else {
          const Vec3 d(rh.ray.dir_x[i], rh.ray.dir_y[i], rh.ray.dir_z[i]);
          const float lambert = std::abs(t.normal.dot(d)) / std::sqrt(d.squaredNorm());
          shade = Vec3::Constant((kAmbient + (1.0f - kAmbient) * lambert) * 255.0f);
        }
        std::uint8_t* p = out.rgb.data.data() + 3 * px;
        for (int ch = 0; ch < 3; ++ch) p[ch] = std::uint8_t(std::clamp(albedo[ch] * shade[ch] + 0.5f, 0.0f, 255.0f));
      }
    }
  }

  assets::ScenePtr scene_;
  std::unique_ptr<ThreadPool> pool_;
  RTCDevice device_ = nullptr;
  RTCScene rtc_ = nullptr;
  std::vector<TriInfo> tri_;
};

const EmbreeRenderer& asEmbree(const Renderer& r, const char* what) {
  const auto* e = dynamic_cast<const EmbreeRenderer*>(&r);
  if (!e) throw Error(what, "needs the Embree backend, this renderer is '" + r.name() + "'");
  return *e;
}

}  // namespace

std::unique_ptr<Renderer> makeEmbreeRenderer(assets::ScenePtr scene, int threads) {
  if (!scene) throw Error("embree", "no scene");
  return std::make_unique<EmbreeRenderer>(std::move(scene), threads);
}

struct RawTraceBench::Impl {
  const EmbreeRenderer* renderer = nullptr;
  Intrinsics k;
  bool store = true;
  std::vector<RTCRay16> rays;  // stored mode; RTCRay16 is 64-byte aligned, C++17 vector honours it
  std::vector<EmbreeRenderer::Mask> valid;
  std::vector<ViewRays> gens;  // generated mode
  std::size_t count = 0, blocks_per_view = 0;
  int blocks_x = 0;
  std::unique_ptr<ThreadPool> pool;
};

RawTraceBench::RawTraceBench(const Renderer& r, const std::vector<CameraPose>& poses, const Intrinsics& k, int threads,
                             bool store)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.renderer = &asEmbree(r, "RawTraceBench");
  m.k = k;
  m.store = store;
  m.pool = std::make_unique<ThreadPool>(threads, setFtzDaz);
  m.blocks_x = (k.width + kBlock - 1) / kBlock;
  m.blocks_per_view = std::size_t(m.blocks_x) * ((k.height + kBlock - 1) / kBlock);
  m.count = poses.size() * std::size_t(k.width) * k.height;
  for (const auto& p : poses) m.gens.emplace_back(p, k);
  if (store) {
    std::vector<RTCRayHit16> packets;
    for (const auto& g : m.gens) m.renderer->fillPackets(g, k.width, k.height, packets, m.valid);
    m.rays.reserve(packets.size());
    for (const auto& p : packets) m.rays.push_back(p.ray);
  }
}

RawTraceBench::~RawTraceBench() = default;

std::size_t RawTraceBench::rays() const { return impl_->count; }

std::size_t RawTraceBench::trace() const {
  ScopedFtz ftz;
  const Impl& m = *impl_;
  const RTCScene scene = m.renderer->rtcScene();
  std::vector<std::size_t> hits(std::size_t(m.pool->threads()) * 8, 0);  // padded against false sharing
  auto count = [](const RTCRayHit16& rh, const int* valid) {
    std::size_t h = 0;
    for (int i = 0; i < 16; ++i) h += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID && valid[i];
    return h;
  };
  if (m.store) {
    // Work unit: 16 consecutive packets = one 16x16 block when the view is a multiple of 16.
    const std::size_t n = m.rays.size();
    m.pool->parallelFor((n + 15) / 16, [&](std::size_t job, int tid) {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      RTCRayHit16 rh;
      std::size_t h = 0;
      for (std::size_t p = job * 16; p < std::min(n, job * 16 + 16); ++p) {
        rh.ray = m.rays[p];
        for (int i = 0; i < 16; ++i) rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect16(m.valid[p].v, scene, &ctx, &rh);
        h += count(rh, m.valid[p].v);
      }
      hits[std::size_t(tid) * 8] += h;
    });
  } else {
    const int w = m.k.width, hgt = m.k.height;
    m.pool->parallelFor(m.gens.size() * m.blocks_per_view, [&](std::size_t job, int tid) {
      const ViewRays& gen = m.gens[job / m.blocks_per_view];
      const std::size_t b = job % m.blocks_per_view;
      const int bx0 = int(b % std::size_t(m.blocks_x)) * kBlock, by0 = int(b / std::size_t(m.blocks_x)) * kBlock;
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      RTCRayHit16 rh;
      alignas(64) int valid[16];
      std::size_t h = 0;
      for (int y0 = by0; y0 < std::min(hgt, by0 + kBlock); y0 += kTile)
        for (int x0 = bx0; x0 < std::min(w, bx0 + kBlock); x0 += kTile) {
          fillPacket(gen, x0, y0, w, hgt, rh, valid);
          rtcIntersect16(valid, scene, &ctx, &rh);
          h += count(rh, valid);
        }
      hits[std::size_t(tid) * 8] += h;
    });
  }
  std::size_t total = 0;
  for (std::size_t h : hits) total += h;
  return total;
}

}  // namespace emnav::render
