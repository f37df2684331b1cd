// A small 2D drawing surface on an ImageRGB, for plan images, nav-graph images and rollout
// maps: lines (anti-aliased or plain, any width), filled polygons, circles and discs,
// rectangles, text (stb_easy_font, scalable), all with alpha blending; and MapTransform, the
// world (metres, xy) -> pixel mapping of a top-down map.
//
// Pixel coordinates are floats with pixel centres at +0.5 (as render/camera.h): the pixel
// (i, j) covers [i, i+1) x [j, j+1), row 0 at the top. Everything is clipped to the image.
#pragma once

#include "render/color.h"
#include "render/image.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace emnav::render {

using Vec2 = Eigen::Vector2f;

// World xy (metres, z up) -> image pixels, y up in the world is up in the image:
//   px = offset_x + scale * x,   py = offset_y - scale * y.
class MapTransform {
 public:
  MapTransform() = default;
  MapTransform(float pixels_per_metre, float offset_x, float offset_y, int width, int height)
      : scale_(pixels_per_metre), ox_(offset_x), oy_(offset_y), width_(width), height_(height) {}

  // Fits the world box [lo, hi] into a width x height image with `margin` pixels on every
  // side, keeping the aspect ratio and centring the box.
  static MapTransform fit(const Vec2& lo, const Vec2& hi, int width, int height, float margin = 10.0f);
  // Chooses the image size for a fixed resolution: the box at `pixels_per_metre` plus the margin.
  static MapTransform fitScale(const Vec2& lo, const Vec2& hi, float pixels_per_metre, float margin = 10.0f);
  // The plan.png convention of one-floor houses, generated (scenes/plan_image.cpp) or imported
  // (`emnav import`), which rollout maps rely on to draw over a plan: the footprint [lo, hi]
  // grown by 0.3 m on every side, at pixels_per_metre, with a 12 px margin.
  static MapTransform plan(const Vec2& lo, const Vec2& hi, float pixels_per_metre = 48.0f) {
    return fitScale(lo - Vec2(0.3f, 0.3f), hi + Vec2(0.3f, 0.3f), pixels_per_metre, 12.0f);
  }

  Vec2 toPixel(const Vec2& world) const { return {ox_ + scale_ * world.x(), oy_ - scale_ * world.y()}; }
  Vec2 toPixel(float x, float y) const { return toPixel(Vec2(x, y)); }
  Vec2 toWorld(const Vec2& pixel) const { return {(pixel.x() - ox_) / scale_, (oy_ - pixel.y()) / scale_}; }
  float toPixels(float metres) const { return metres * scale_; }  // lengths
  float scale() const { return scale_; }                          // pixels per metre
  float offsetX() const { return ox_; }
  float offsetY() const { return oy_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  float scale_ = 1.0f, ox_ = 0.0f, oy_ = 0.0f;
  int width_ = 0, height_ = 0;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = colors::kWhite);
  explicit Canvas(ImageRGB image);  // draws over an existing image (3 channels)

  int width() const { return img_.width; }
  int height() const { return img_.height; }
  const ImageRGB& image() const { return img_; }
  ImageRGB& image() { return img_; }
  ImageRGB take() { return std::move(img_); }

  void clear(Rgb c);
  // dst = dst * (1 - alpha) + c * alpha, for one pixel (ignored outside the image).
  void blend(int x, int y, Rgb c, float alpha = 1.0f);
  Rgb get(int x, int y) const;

  // Axis-aligned rectangle [x0, x1) x [y0, y1) in pixel coordinates; partial pixels get
  // fractional coverage.
  void fillRect(float x0, float y0, float x1, float y1, Rgb c, float alpha = 1.0f);
  void strokeRect(float x0, float y0, float x1, float y1, Rgb c, float width = 1.0f, float alpha = 1.0f);

  // A segment with round caps, `width` pixels wide.
  void line(const Vec2& a, const Vec2& b, Rgb c, float width = 1.0f, float alpha = 1.0f, bool antialias = true);
  void polyline(const std::vector<Vec2>& pts, Rgb c, float width = 1.0f, float alpha = 1.0f, bool closed = false,
                bool antialias = true);
  // An arrow from a to b with a filled head `head` pixels long.
  void arrow(const Vec2& a, const Vec2& b, Rgb c, float width = 1.5f, float head = 8.0f, float alpha = 1.0f);

  // Filled polygon, even-odd rule (holes by winding a second ring into the same list are not
  // supported: pass simple polygons). Anti-aliased by 4 sub-scanlines with exact horizontal
  // coverage; plain samples pixel centres only (crisp masks).
  void fillPolygon(const std::vector<Vec2>& pts, Rgb c, float alpha = 1.0f, bool antialias = true);

  void disc(const Vec2& centre, float radius, Rgb c, float alpha = 1.0f, bool antialias = true);
  void circle(const Vec2& centre, float radius, Rgb c, float width = 1.0f, float alpha = 1.0f, bool antialias = true);

  // ASCII text, top-left corner at `pos`; scale 1 is stb_easy_font's ~7 px high glyphs,
  // '\n' starts a new line.
  void text(const Vec2& pos, const std::string& s, Rgb c, float scale = 1.0f, float alpha = 1.0f);
  static Vec2 textSize(const std::string& s, float scale = 1.0f);  // width, height in pixels

  // Copies src (3 channels) with its top-left at (x, y), clipped; scaled by nearest
  // neighbour to dst_width x dst_height when those are > 0.
  void blit(const ImageRGB& src, int x, int y, int dst_width = 0, int dst_height = 0);

 private:
  // Shades every pixel in [x0, x1) x [y0, y1) by coverage(px_centre_x, px_centre_y) in [0, 1].
  template <typename Coverage>
  void shade(float x0, float y0, float x1, float y1, Rgb c, float alpha, Coverage&& coverage);
  ImageRGB img_;
};

}  // namespace emnav::render
