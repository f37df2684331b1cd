#include "render/renderer.h"

#include "assets/core/error.h"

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

}  // namespace emnav::render
