// makeRenderer (renderer.h): the one place that knows every backend, apart from the interface
// the backends implement, so that no backend's header is included by the interface's module.
#include "assets/core/error.h"
#include "render/embree_renderer.h"
#include "render/osmesa_renderer.h"
#include "render/renderer.h"

namespace emnav::render {

std::unique_ptr<Renderer> makeRenderer(assets::ScenePtr scene, const RendererConfig& cfg) {
  if (cfg.backend == "embree") return makeEmbreeRenderer(std::move(scene), cfg.threads);
  if (cfg.backend == "osmesa") return makeOsmesaRenderer(std::move(scene), cfg.threads);
  throw Error("--renderer " + cfg.backend, "unknown rendering backend (expected embree or osmesa)");
}

}  // namespace emnav::render
