#include "render/renderer.h"

#include "assets/core/error.h"
#include "render/embree_renderer.h"
#include "render/osmesa_renderer.h"
#include "render/ray_tracer.h"

namespace emnav::render {

void Renderer::renderViews(const std::vector<CameraPose>& poses, const Intrinsics& k, const RenderOptions& opt,
                           std::vector<Frame>& out) const {
  out.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) render(poses[i], k, opt, out[i]);
}

void resolveSemantics(const assets::Scene& scene, Frame& f) {
  const ImageI& tri = f.triangle;
  f.object = ImageI(tri.width, tri.height, 1, 0);
  f.category = ImageI(tri.width, tri.height, 1, 0);
  f.region = ImageI(tri.width, tri.height, 1, -1);
  for (std::size_t i = 0; i < tri.data.size(); ++i) {
    const int t = tri.data[i] - 1;
    if (t < 0) continue;
    f.object.data[i] = scene.triangle_object[std::size_t(t)];
    f.category.data[i] = scene.categoryOfTriangle(std::size_t(t));
    f.region.data[i] = scene.triangle_region[std::size_t(t)];
  }
}

std::unique_ptr<Renderer> makeRenderer(assets::ScenePtr scene, const RendererConfig& cfg) {
  if (cfg.backend == "embree") return makeEmbreeRenderer(std::move(scene), cfg.threads);
  if (cfg.backend == "osmesa") return makeOsmesaRenderer(std::move(scene), cfg.threads);
  throw Error("--renderer " + cfg.backend, "unknown rendering backend (expected embree or osmesa)");
}

const RayTracer& requireRayTracer(const Renderer& r, const char* what) {
  if (const RayTracer* t = r.rayTracer()) return *t;
  throw Error(what, "needs a ray-tracing backend (embree), this renderer is '" + r.name() + "'");
}

}  // namespace emnav::render
