#include "render/canvas.h"

#include "assets/core/error.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>

namespace emnav::render {

MapTransform MapTransform::fit(const Vec2& lo, const Vec2& hi, int width, int height, float margin) {
  if (width <= 0 || height <= 0) throw Error("MapTransform", "image size must be positive");
  const float dx = std::max(hi.x() - lo.x(), 1e-3f), dy = std::max(hi.y() - lo.y(), 1e-3f);
  const float aw = std::max(1.0f, float(width) - 2.0f * margin), ah = std::max(1.0f, float(height) - 2.0f * margin);
  const float s = std::min(aw / dx, ah / dy);
  const float cx = 0.5f * (lo.x() + hi.x()), cy = 0.5f * (lo.y() + hi.y());
  return MapTransform(s, 0.5f * float(width) - s * cx, 0.5f * float(height) + s * cy, width, height);
}

MapTransform MapTransform::fitScale(const Vec2& lo, const Vec2& hi, float pixels_per_metre, float margin) {
  if (!(pixels_per_metre > 0.0f)) throw Error("MapTransform", "pixels per metre must be positive");
  const float dx = std::max(hi.x() - lo.x(), 0.0f), dy = std::max(hi.y() - lo.y(), 0.0f);
  const int w = std::max(1, int(std::ceil(dx * pixels_per_metre + 2.0f * margin)));
  const int h = std::max(1, int(std::ceil(dy * pixels_per_metre + 2.0f * margin)));
  const float cx = 0.5f * (lo.x() + hi.x()), cy = 0.5f * (lo.y() + hi.y());
  const float s = pixels_per_metre;
  return MapTransform(s, 0.5f * float(w) - s * cx, 0.5f * float(h) + s * cy, w, h);
}

Canvas::Canvas(int width, int height, Rgb bg) : img_(std::max(0, width), std::max(0, height), 3, 0) { clear(bg); }

Canvas::Canvas(ImageRGB image) : img_(std::move(image)) {
  if (img_.channels != 3) throw Error("Canvas", "needs a 3-channel image");
}

void Canvas::clear(Rgb c) {
  for (std::size_t i = 0; i + 2 < img_.data.size(); i += 3) {
    img_.data[i] = c.r;
    img_.data[i + 1] = c.g;
    img_.data[i + 2] = c.b;
  }
}

void Canvas::blend(int x, int y, Rgb c, float alpha) {
  if (x < 0 || y < 0 || x >= img_.width || y >= img_.height || !(alpha > 0.0f)) return;
  std::uint8_t* p = img_.pixel(x, y);
  if (alpha >= 1.0f) {
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
    return;
  }
  auto mixc = [alpha](std::uint8_t d, std::uint8_t s) {
    return std::uint8_t(std::clamp(float(d) + (float(s) - float(d)) * alpha + 0.5f, 0.0f, 255.0f));
  };
  p[0] = mixc(p[0], c.r), p[1] = mixc(p[1], c.g), p[2] = mixc(p[2], c.b);
}

Rgb Canvas::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return {};
  const std::uint8_t* p = img_.pixel(x, y);
  return {p[0], p[1], p[2]};
}

template <typename Coverage>
void Canvas::shade(float x0, float y0, float x1, float y1, Rgb c, float alpha, Coverage&& coverage) {
  const int ix0 = std::max(0, int(std::floor(x0))), iy0 = std::max(0, int(std::floor(y0)));
  const int ix1 = std::min(img_.width, int(std::ceil(x1))), iy1 = std::min(img_.height, int(std::ceil(y1)));
  for (int y = iy0; y < iy1; ++y)
    for (int x = ix0; x < ix1; ++x) {
      const float cov = coverage(float(x) + 0.5f, float(y) + 0.5f);
      if (cov > 0.0f) blend(x, y, c, alpha * std::min(cov, 1.0f));
    }
}

void Canvas::fillRect(float x0, float y0, float x1, float y1, Rgb c, float alpha) {
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  // Exact area coverage of each pixel by the rectangle.
  shade(x0, y0, x1, y1, c, alpha, [&](float px, float py) {
    const float cx = std::min(x1, px + 0.5f) - std::max(x0, px - 0.5f);
    const float cy = std::min(y1, py + 0.5f) - std::max(y0, py - 0.5f);
    return std::max(0.0f, cx) * std::max(0.0f, cy);
  });
}

void Canvas::strokeRect(float x0, float y0, float x1, float y1, Rgb c, float width, float alpha) {
  polyline({Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, c, width, alpha, /*closed=*/true, false);
}

namespace {
float segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (p - (a + t * ab)).norm();
}
}  // namespace

void Canvas::line(const Vec2& a, const Vec2& b, Rgb c, float width, float alpha, bool antialias) {
  const float hw = std::max(width, antialias ? 0.5f : 1.0f) * 0.5f;
  // A hairline thinner than a pixel keeps its visual weight by fading instead of vanishing.
  const float fade = antialias ? std::min(1.0f, width) : 1.0f;
  const float pad = hw + 1.0f;
  shade(std::min(a.x(), b.x()) - pad, std::min(a.y(), b.y()) - pad, std::max(a.x(), b.x()) + pad,
        std::max(a.y(), b.y()) + pad, c, alpha * fade, [&](float px, float py) {
          const float d = segmentDistance(Vec2(px, py), a, b);
          if (!antialias) return d <= hw ? 1.0f : 0.0f;
          return std::clamp(hw + 0.5f - d, 0.0f, 1.0f);
        });
}

void Canvas::polyline(const std::vector<Vec2>& pts, Rgb c, float width, float alpha, bool closed, bool antialias) {
  if (pts.empty()) return;
  if (pts.size() == 1) {
    disc(pts[0], width * 0.5f, c, alpha, antialias);
    return;
  }
  if (alpha >= 1.0f) {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) line(pts[i], pts[i + 1], c, width, alpha, antialias);
    if (closed && pts.size() > 2) line(pts.back(), pts.front(), c, width, alpha, antialias);
    return;
  }
  // Translucent: blend the union of segments once, so joints are not darker.
  const float hw = std::max(width, antialias ? 0.5f : 1.0f) * 0.5f;
  Vec2 lo = pts[0], hi = pts[0];
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const std::size_t n = pts.size(), segs = closed && n > 2 ? n : n - 1;
  shade(lo.x() - hw - 1, lo.y() - hw - 1, hi.x() + hw + 1, hi.y() + hw + 1, c, alpha, [&](float px, float py) {
    float d = INFINITY;
    for (std::size_t i = 0; i < segs; ++i) d = std::min(d, segmentDistance(Vec2(px, py), pts[i], pts[(i + 1) % n]));
    if (!antialias) return d <= hw ? 1.0f : 0.0f;
    return std::clamp(hw + 0.5f - d, 0.0f, 1.0f);
  });
}

void Canvas::arrow(const Vec2& a, const Vec2& b, Rgb c, float width, float head, float alpha) {
  const Vec2 d = b - a;
  const float len = d.norm();
  if (len <= 0.0f) return;
  const Vec2 u = d / len, n(-u.y(), u.x());
  head = std::min(head, len);
  const Vec2 base = b - u * head;
  line(a, base, c, width, alpha);
  fillPolygon({b, base + n * (head * 0.45f), base - n * (head * 0.45f)}, c, alpha);
}

void Canvas::fillPolygon(const std::vector<Vec2>& pts, Rgb c, float alpha, bool antialias) {
  if (pts.size() < 3 || img_.empty()) return;
  float ylo = pts[0].y(), yhi = pts[0].y(), xlo = pts[0].x(), xhi = pts[0].x();
  for (const auto& p : pts)
    ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y()), xlo = std::min(xlo, p.x()), xhi = std::max(xhi, p.x());
  const int y0 = std::max(0, int(std::floor(ylo))), y1 = std::min(img_.height, int(std::ceil(yhi)));
  const int x0 = std::max(0, int(std::floor(xlo))), x1 = std::min(img_.width, int(std::ceil(xhi)));
  if (y0 >= y1 || x0 >= x1) return;
  const int subs = antialias ? 4 : 1;
  std::vector<float> cover(std::size_t(x1 - x0));
  std::vector<float> xs;
  const std::size_t n = pts.size();
  for (int y = y0; y < y1; ++y) {
    std::fill(cover.begin(), cover.end(), 0.0f);
    for (int s = 0; s < subs; ++s) {
      const float sy = float(y) + (float(s) + 0.5f) / float(subs);
      xs.clear();
      for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = pts[j];
        const Vec2& b = pts[i];
        if ((a.y() > sy) != (b.y() > sy)) xs.push_back(a.x() + (sy - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const float xa = std::max(xs[k], float(x0)), xb = std::min(xs[k + 1], float(x1));
        if (xb <= xa) continue;
        if (!antialias) {
          // Pixels whose centre lies inside the span.
          const int pa = std::max(x0, int(std::ceil(xa - 0.5f))), pb = std::min(x1, int(std::ceil(xb - 0.5f)));
          for (int x = pa; x < pb; ++x) cover[std::size_t(x - x0)] += 1.0f;
          continue;
        }
        const int pa = int(std::floor(xa)), pb = std::min(x1 - 1, int(std::floor(xb)));
        for (int x = pa; x <= pb; ++x) {
          const float w = std::min(xb, float(x + 1)) - std::max(xa, float(x));
          if (w > 0.0f) cover[std::size_t(x - x0)] += w;
        }
      }
    }
    for (int x = x0; x < x1; ++x) {
      const float cov = cover[std::size_t(x - x0)] / float(subs);
      if (cov > 0.0f) blend(x, y, c, alpha * std::min(cov, 1.0f));
    }
  }
}

void Canvas::disc(const Vec2& o, float r, Rgb c, float alpha, bool antialias) {
  if (r <= 0.0f) return;
  shade(o.x() - r - 1, o.y() - r - 1, o.x() + r + 1, o.y() + r + 1, c, alpha, [&](float px, float py) {
    const float d = (Vec2(px, py) - o).norm();
    if (!antialias) return d <= r ? 1.0f : 0.0f;
    return std::clamp(r + 0.5f - d, 0.0f, 1.0f);
  });
}

void Canvas::circle(const Vec2& o, float r, Rgb c, float width, float alpha, bool antialias) {
  const float hw = std::max(width, antialias ? 0.5f : 1.0f) * 0.5f;
  shade(o.x() - r - hw - 1, o.y() - r - hw - 1, o.x() + r + hw + 1, o.y() + r + hw + 1, c, alpha,
        [&](float px, float py) {
          const float d = std::abs((Vec2(px, py) - o).norm() - r);
          if (!antialias) return d <= hw ? 1.0f : 0.0f;
          return std::clamp(hw + 0.5f - d, 0.0f, 1.0f);
        });
}

namespace {
// stb_easy_font wants a mutable char*; it only handles printable ASCII.
std::string asciiCopy(const std::string& s) {
  std::string t;
  t.reserve(s.size());
  for (char ch : s) t.push_back((ch == '\n' || (ch >= 32 && ch < 127)) ? ch : '?');
  return t;
}
}  // namespace

void Canvas::text(const Vec2& pos, const std::string& s, Rgb c, float scale, float alpha) {
  if (s.empty() || scale <= 0.0f) return;
  std::string t = asciiCopy(s);
  // ~270 bytes per character per the header, 16 bytes per vertex.
  std::vector<float> buf((t.size() + 1) * 300 / sizeof(float) + 64);
  const int quads = stb_easy_font_print(0.0f, 0.0f, t.data(), nullptr, buf.data(), int(buf.size() * sizeof(float)));
  const float* v = buf.data();
  for (int q = 0; q < quads; ++q, v += 16) {
    // Vertex layout: x, y, z, rgba (4 floats per vertex); corners 0 and 2 are opposite.
    const float qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];
    fillRect(pos.x() + qx0 * scale, pos.y() + qy0 * scale, pos.x() + qx1 * scale, pos.y() + qy1 * scale, c, alpha);
  }
}

Vec2 Canvas::textSize(const std::string& s, float scale) {
  std::string t = asciiCopy(s);
  return Vec2(float(stb_easy_font_width(t.data())) * scale, float(stb_easy_font_height(t.data())) * scale);
}

void Canvas::blit(const ImageRGB& src, int x, int y, int dw, int dh) {
  if (src.empty() || src.channels < 3) return;
  if (dw <= 0) dw = src.width;
  if (dh <= 0) dh = src.height;
  for (int j = std::max(0, -y); j < dh && y + j < img_.height; ++j) {
    const int sy = std::min(src.height - 1, int((long long)(j)*src.height / dh));
    for (int i = std::max(0, -x); i < dw && x + i < img_.width; ++i) {
      const int sx = std::min(src.width - 1, int((long long)(i)*src.width / dw));
      const std::uint8_t* s = src.pixel(sx, sy);
      std::uint8_t* d = img_.pixel(x + i, y + j);
      d[0] = s[0], d[1] = s[1], d[2] = s[2];
    }
  }
}

}  // namespace emnav::render
