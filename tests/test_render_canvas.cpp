// Canvas drawing and MapTransform: pixel values checked against geometry.
#include "render/canvas.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav::render;

TEST(MapTransform, RoundTripsAndKeepsYUp) {
  const auto t = MapTransform::fit(Vec2(-3, 1), Vec2(7, 6), 400, 300, 20.0f);
  // 10 m x 5 m into 360 x 260 pixels: the width limits, 36 px/m.
  EXPECT_NEAR(t.scale(), 36.0f, 1e-4f);
  for (const Vec2& w : {Vec2(-3, 1), Vec2(7, 6), Vec2(0.25f, 3.5f), Vec2(100, -50)}) {
    const Vec2 back = t.toWorld(t.toPixel(w));
    EXPECT_NEAR(back.x(), w.x(), 1e-3f);
    EXPECT_NEAR(back.y(), w.y(), 1e-3f);
  }
  // The box is centred with the margin on the limiting axis; larger world y is higher up.
  EXPECT_NEAR(t.toPixel(Vec2(-3, 1)).x(), 20.0f, 1e-3f);
  EXPECT_NEAR(t.toPixel(Vec2(7, 1)).x(), 380.0f, 1e-3f);
  EXPECT_NEAR(t.toPixel(Vec2(2, 3.5f)).y(), 150.0f, 1e-3f);
  EXPECT_LT(t.toPixel(Vec2(0, 6)).y(), t.toPixel(Vec2(0, 1)).y());
  EXPECT_NEAR(t.toPixel(Vec2(0, 1)).y() - t.toPixel(Vec2(0, 6)).y(), 5 * 36.0f, 1e-3f);

  const auto s = MapTransform::fitScale(Vec2(0, 0), Vec2(4, 2), 50.0f, 5.0f);
  EXPECT_EQ(s.width(), 210);
  EXPECT_EQ(s.height(), 110);
  EXPECT_NEAR(s.toPixel(Vec2(0, 0)).x(), 5.0f, 1e-3f);
  EXPECT_NEAR(s.toPixel(Vec2(0, 0)).y(), 105.0f, 1e-3f);
}

TEST(Canvas, FilledPolygonCoversItsArea) {
  Canvas c(100, 100, colors::kBlack);
  // A right triangle with legs 60 px: area 1800 px^2.
  c.fillPolygon({Vec2(10, 10), Vec2(70, 10), Vec2(10, 70)}, colors::kWhite);
  double sum = 0;
  for (std::size_t i = 0; i < c.image().data.size(); i += 3) sum += c.image().data[i] / 255.0;
  EXPECT_NEAR(sum, 1800.0, 1800.0 * 0.01);
  EXPECT_EQ(c.get(20, 20), colors::kWhite);
  EXPECT_EQ(c.get(60, 60), colors::kBlack);
  // Plain (not anti-aliased) fill: every pixel is either colour.
  Canvas p(50, 50, colors::kBlack);
  p.fillPolygon({Vec2(5.3f, 5.3f), Vec2(40.7f, 8.1f), Vec2(20.2f, 44.9f)}, colors::kRed, 1.0f, false);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 50; ++x) {
      const Rgb v = p.get(x, y);
      EXPECT_TRUE(v == colors::kBlack || v == colors::kRed);
    }
}

TEST(Canvas, LinesDiscsAndRectanglesHaveTheirSize) {
  Canvas c(200, 100, colors::kBlack);
  c.line(Vec2(20, 50.5f), Vec2(180, 50.5f), colors::kWhite, 5.0f, 1.0f, /*antialias=*/false);
  // A horizontal line 5 px wide centred on row 50: rows 48..52 set, 47 and 53 not.
  for (int y = 46; y <= 54; ++y) EXPECT_EQ(c.get(100, y) == colors::kWhite, y >= 48 && y <= 52) << y;
  EXPECT_EQ(c.get(10, 50), colors::kBlack);  // beyond the round cap

  Canvas d(100, 100, colors::kBlack);
  d.disc(Vec2(50, 50), 20.0f, colors::kWhite);
  double area = 0;
  for (std::size_t i = 0; i < d.image().data.size(); i += 3) area += d.image().data[i] / 255.0;
  EXPECT_NEAR(area, M_PI * 400.0, M_PI * 400.0 * 0.02);

  Canvas r(20, 20, colors::kBlack);
  r.fillRect(2.0f, 3.0f, 7.5f, 10.0f, colors::kWhite);
  EXPECT_EQ(r.get(2, 3), colors::kWhite);
  EXPECT_EQ(r.get(6, 9), colors::kWhite);
  EXPECT_EQ(r.get(7, 5).r, 128);  // half-covered column
  EXPECT_EQ(r.get(8, 5), colors::kBlack);
  EXPECT_EQ(r.get(2, 10), colors::kBlack);
}

TEST(Canvas, AlphaBlends) {
  Canvas c(10, 10, Rgb{200, 0, 100});
  c.fillRect(0, 0, 10, 10, Rgb{0, 200, 100}, 0.25f);
  EXPECT_EQ(c.get(5, 5), (Rgb{150, 50, 100}));
}

TEST(Canvas, TextIsDrawnAndMeasured) {
  Canvas c(120, 40, colors::kWhite);
  const Vec2 size = Canvas::textSize("Hello", 2.0f);
  EXPECT_GT(size.x(), 30.0f);
  EXPECT_GT(size.y(), 10.0f);
  c.text(Vec2(5, 5), "Hello", colors::kBlack, 2.0f);
  int dark = 0, outside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x) {
      if (c.get(x, y).r >= 128) continue;
      ++dark;
      if (x < 5 || y < 5 || x > 5 + size.x() + 1 || y > 5 + size.y() + 1) ++outside;
    }
  EXPECT_GT(dark, 50);
  EXPECT_EQ(outside, 0);
}

TEST(Canvas, BlitScales) {
  ImageRGB src(2, 2, 3, 0);
  src.at(1, 0, 0) = 255;  // top-right red
  Canvas c(10, 10, colors::kWhite);
  c.blit(src, 2, 2, 4, 4);
  EXPECT_EQ(c.get(2, 2), colors::kBlack);
  EXPECT_EQ(c.get(5, 3), (Rgb{255, 0, 0}));
  EXPECT_EQ(c.get(5, 5), colors::kBlack);
  EXPECT_EQ(c.get(6, 6), colors::kWhite);
}
