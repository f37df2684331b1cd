// A dodecagonal room whose 12 walls each have three coloured bands, one band per view: the
// centre pixel of view v (heading v % 12, elevation v / 12) must see band v, with the light
// model's colour, the right object id and the analytic depth. The contact sheet and the
// equirectangular panorama must show the same bands where their layouts say.
#include "assets/core/error.h"
#include "assets/scene_builder.h"
#include "render/contact_sheet.h"
#include "render/panorama.h"
#include "render/ray_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace emnav;
using assets::Vec3;

namespace {

constexpr float kApothem = 3.0f;                       // camera to every wall, horizontally
constexpr float kCamZ = 2.0f;                          // camera height; ceiling at 4 m
constexpr float kBands[4] = {0.0f, 1.0f, 3.0f, 4.0f};  // band e spans [kBands[e], kBands[e+1])

Vec3 bandColour(int view) {
  // 36 well separated albedos.
  const int h = view % 12, e = view / 12;
  return Vec3(0.15f + 0.07f * float(h), 0.2f + 0.3f * float(e), 0.9f - 0.06f * float(h));
}

struct Room {
  assets::ScenePtr scene;
  int band_object[36];
};

Room bandedRoom() {
  assets::SceneBuilder b;
  Room room;
  const float rv = kApothem / std::cos(float(M_PI) / 12.0f);  // vertex radius
  for (int h = 0; h < 12; ++h) {
    const float a0 = (float(h) - 0.5f) * float(M_PI) / 6.0f, a1 = (float(h) + 0.5f) * float(M_PI) / 6.0f;
    // Heading a: direction (sin a, cos a).
    const Vec3 p0(rv * std::sin(a0), rv * std::cos(a0), 0), p1(rv * std::sin(a1), rv * std::cos(a1), 0);
    for (int e = 0; e < 3; ++e) {
      const int v = 12 * e + h;
      const int m = b.addMaterial("band" + std::to_string(v), bandColour(v));
      const int o = b.addObject("band" + std::to_string(v), "wall");
      room.band_object[v] = o;
      const Vec3 lo(0, 0, kBands[e]), hi(0, 0, kBands[e + 1]);
      b.quad(p0 + lo, p1 + lo, p1 + hi, p0 + hi, m, o);
    }
  }
  room.scene = std::make_shared<const assets::Scene>(b.build());
  return room;
}

// The light model of renderer.h for a ray hitting a vertical wall head-on at elevation e.
Vec3 expectedRgb(int view) {
  const float lambert = std::cos(render::viewElevation(view));
  return bandColour(view) * (render::kAmbient + (1.0f - render::kAmbient) * lambert) * 255.0f;
}

}  // namespace

TEST(PanoramaViews, EveryHeadingAndElevationSeesItsWallBand) {
  const Room room = bandedRoom();
  auto r = render::makeRenderer(room.scene, {"embree", 2});
  const render::Intrinsics k{33, 25, float(M_PI) / 3.0f};  // odd sizes: the centre pixel is on the axis
  const render::Vec3 cam(0, 0, kCamZ);
  const render::Panorama pano = render::renderPanorama(*r, cam, k);
  ASSERT_EQ(pano.views.size(), 36u);
  for (int v = 0; v < 36; ++v) {
    const render::Frame& f = pano.views[std::size_t(v)];
    const int cx = k.width / 2, cy = k.height / 2;
    EXPECT_EQ(f.object.at(cx, cy), room.band_object[v]) << "view " << v;
    const Vec3 want = expectedRgb(v);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(float(f.rgb.at(cx, cy, c)), want[c], 1.5f) << "view " << v << " channel " << c;
    // z-depth along the axis: horizontal distance 3 m over cos(elevation).
    EXPECT_NEAR(f.depth.at(cx, cy), kApothem / std::cos(render::viewElevation(v)), 1e-3f) << "view " << v;
    EXPECT_EQ(render::nearestView(render::viewHeading(v), render::viewElevation(v)), v);
  }
  // Looking down, the top of the image is higher up the wall than the bottom.
  const render::Frame& down = pano.views[0];
  EXPECT_EQ(down.object.at(16, 24), 0);                    // below the floor edge: nothing (no floor)
  EXPECT_EQ(down.object.at(16, 0), room.band_object[12]);  // the middle band above
}

TEST(PanoramaViews, ContactSheetPutsUpOnTopAndHeadingsLeftToRight) {
  const Room room = bandedRoom();
  auto r = render::makeRenderer(room.scene, {"embree", 2});
  const render::Intrinsics k{21, 15, float(M_PI) / 3.0f};
  const render::Panorama pano = render::renderPanorama(*r, render::Vec3(0, 0, kCamZ), k);
  const int gap = 3;
  const render::ImageRGB sheet = render::contactSheet(pano, gap);
  ASSERT_EQ(sheet.width, 12 * 21 + 13 * gap);
  ASSERT_EQ(sheet.height, 3 * 15 + 4 * gap);
  for (int v = 0; v < 36; ++v) {
    const int col = v % 12, row = 2 - v / 12;
    const int x = gap + col * (21 + gap) + 10, y = gap + row * (15 + gap) + 7;
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(sheet.at(x, y, c), pano.views[std::size_t(v)].rgb.at(10, 7, c)) << "view " << v;
  }
  EXPECT_EQ(sheet.at(1, 1, 0), 40);  // the gap colour
}

TEST(PanoramaViews, EquirectangularSeesTheBandsAtTheirHeadingAndElevation) {
  const Room room = bandedRoom();
  auto r = render::makeRenderer(room.scene, {"embree", 2});
  const int W = 720, H = 360;  // half a degree per pixel
  const render::Frame eq = render::renderEquirect(*r, render::Vec3(0, 0, kCamZ), W, H);
  ASSERT_EQ(eq.depth.width, W);
  for (int v = 0; v < 36; ++v) {
    const float heading = render::viewHeading(v), elev = render::viewElevation(v);
    // Pixel whose centre looks (nearly) at this heading and elevation.
    float hw = heading > float(M_PI) ? heading - 2.0f * float(M_PI) : heading;
    const int x = std::min(W - 1, int((hw / (2.0f * float(M_PI)) + 0.5f) * float(W)));
    const int y = int((0.5f - elev / float(M_PI)) * float(H));
    const render::Vec3 d = render::equirectDirection(W, H, float(x) + 0.5f, float(y) + 0.5f);
    EXPECT_NEAR(d.norm(), 1.0f, 1e-5f);
    EXPECT_EQ(eq.object.at(x, y), room.band_object[v]) << "view " << v;
    // Range to the wall plane along d (the wall facing heading h is at distance 3 m along its normal).
    const render::Vec3 n(std::sin(heading), std::cos(heading), 0);
    EXPECT_NEAR(eq.depth.at(x, y), kApothem / d.dot(n), 1e-3f) << "view " << v;
  }
  // Straight up and down there is nothing (no floor, no ceiling).
  EXPECT_EQ(eq.object.at(W / 2, 0), 0);
  EXPECT_EQ(eq.depth.at(W / 2, H - 1), 0.0f);
}

TEST(PanoramaViews, RenderRaysMatchesViewsForTheSameRays) {
  const Room room = bandedRoom();
  auto r = render::makeRenderer(room.scene, {"embree", 1});
  const render::Intrinsics k{40, 30, float(M_PI) / 3.0f};
  const render::CameraPose pose{render::Vec3(0.3f, -0.2f, kCamZ), 1.1f, 0.2f};
  render::Frame view;
  r->render(pose, k, {}, view);
  render::RayImage rays;
  rays.width = k.width, rays.height = k.height;
  rays.origins = {pose.position};
  const auto cf = render::CameraFrame::of(pose.heading, pose.elevation);
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) rays.directions.push_back(render::pixelRay(cf, k, x + 0.5f, y + 0.5f));
  render::Frame out;
  render::renderRays(*r, rays, {}, out);
  int same_obj = 0;
  for (std::size_t i = 0; i < out.object.data.size(); ++i) {
    same_obj += out.object.data[i] == view.object.data[i];
    EXPECT_NEAR(out.depth.data[i], view.depth.data[i], 1e-4f);
  }
  EXPECT_GE(same_obj, int(out.object.data.size()) - 2);  // band edges may differ by a rounding
  rays.directions.pop_back();
  EXPECT_THROW(render::renderRays(*r, rays, {}, out), Error);
}
