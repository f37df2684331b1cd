#include "render/contact_sheet.h"

#include "assets/core/error.h"
#include "render/canvas.h"

#include <algorithm>
#include <string>

namespace emnav::render {

ImageRGB contactSheet(const std::vector<const ImageRGB*>& views, int gap, bool labels) {
  if (views.size() != std::size_t(kViews))
    throw Error("contact sheet", "needs 36 views, got " + std::to_string(views.size()));
  for (const auto* v : views)
    if (!v || v->empty() || v->channels != 3 || v->width != views[0]->width || v->height != views[0]->height)
      throw Error("contact sheet", "needs 36 RGB views of one size");
  gap = std::max(0, gap);
  const int w = views[0]->width, h = views[0]->height;
  Canvas sheet(kHeadings * w + (kHeadings + 1) * gap, kElevations * h + (kElevations + 1) * gap, Rgb{40, 40, 40});
  for (int v = 0; v < kViews; ++v) {
    const int x = gap + contactSheetColumn(v) * (w + gap), y = gap + contactSheetRow(v) * (h + gap);
    sheet.blit(*views[std::size_t(v)], x, y);
    if (labels) {
      const float scale = std::max(1.0f, float(h) / 96.0f);
      const std::string t = std::to_string(v);
      const Vec2 size = Canvas::textSize(t, scale);
      sheet.fillRect(float(x), float(y), float(x) + size.x() + 4 * scale, float(y) + size.y() + 2 * scale,
                     colors::kBlack, 0.6f);
      sheet.text(Vec2(float(x) + 2 * scale, float(y) + 2 * scale), t, colors::kWhite, scale);
    }
  }
  return sheet.take();
}

ImageRGB contactSheet(const Panorama& pano, int gap, bool labels) {
  std::vector<const ImageRGB*> views;
  for (const auto& f : pano.views) views.push_back(&f.rgb);
  return contactSheet(views, gap, labels);
}

ImageRGB depthToRgb(const ImageF& depth, float max_depth) {
  ImageRGB out(depth.width, depth.height, 3, 0);
  for (std::size_t i = 0; i < depth.data.size(); ++i) {
    const float d = depth.data[i];
    if (!(d > 0.0f)) continue;
    const float t = std::clamp(d / max_depth, 0.0f, 1.0f);
    const auto g = std::uint8_t(255.0f - 215.0f * t + 0.5f);  // never black: black is "no depth"
    out.data[3 * i] = out.data[3 * i + 1] = out.data[3 * i + 2] = g;
  }
  return out;
}

}  // namespace emnav::render
