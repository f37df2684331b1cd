#include "render/plan_view.h"

#include "render/ray_tracer.h"

namespace emnav::render {

ImageRGB renderPlanView(const Renderer& r, const MapTransform& T, float cut_z, float max_depth) {
  RayImage rays;
  rays.width = T.width();
  rays.height = T.height();
  rays.directions.assign(std::size_t(rays.width) * rays.height, Vec3(0, 0, -1));
  rays.origins.reserve(rays.directions.size());
  for (int y = 0; y < rays.height; ++y)
    for (int x = 0; x < rays.width; ++x) {
      const Vec2 w = T.toWorld(Vec2(float(x) + 0.5f, float(y) + 0.5f));
      rays.origins.emplace_back(w.x(), w.y(), cut_z);
    }
  RenderOptions opt;
  opt.outputs = kRGB | kDepth;
  Frame f;
  requireRayTracer(r, "plan view").renderRays(rays, opt, f);
  for (std::size_t i = 0; i < f.depth.data.size(); ++i)
    if (!(f.depth.data[i] > 0) || f.depth.data[i] > max_depth)
      for (int c = 0; c < 3; ++c) f.rgb.data[3 * i + std::size_t(c)] = 255;
  Canvas canvas(std::move(f.rgb));
  for (const auto& region : r.scene().regions) {
    if (region.floor_z > cut_z || region.floor_z < cut_z - 2.0f || region.polygon.size() < 3) continue;
    std::vector<Vec2> px;
    Vec2 centre(0, 0);
    for (const auto& p : region.polygon) px.push_back(T.toPixel(p)), centre += p;
    centre /= float(region.polygon.size());
    canvas.polyline(px, colors::kBlack, 2.0f, 0.8f, /*closed=*/true);
    // A room of no known type (segmented: room_3) by its name.
    const std::string& text = region.label.empty() || region.label == "unknown" ? region.name : region.label;
    const Vec2 size = Canvas::textSize(text, 1.5f);
    canvas.text(T.toPixel(centre) - 0.5f * size, text, colors::kBlack, 1.5f);
  }
  return canvas.take();
}

}  // namespace emnav::render
