// A camera inside an axis-aligned box room: the rendered z-depth equals the analytic one.
#include "assets/scene_builder.h"
#include "render/panorama.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav;
using assets::Vec3;

namespace {

// Room [0,6] x [0,4] x [0,3], walls facing inwards.
assets::ScenePtr boxRoom() {
  assets::SceneBuilder b;
  const int m = b.addMaterial("wall", Vec3(0.8f, 0.8f, 0.8f));
  const int o = b.addObject("room", "wall");
  b.box(Vec3(0, 0, 0), Vec3(6, 4, 3), m, o, /*inward=*/true);
  return std::make_shared<const assets::Scene>(b.build());
}

// z-depth of the ray through pixel (px, py) against the box, computed analytically.
float analyticDepth(const render::CameraPose& pose, const render::Intrinsics& k, float px, float py) {
  const auto f = render::CameraFrame::of(pose.heading, pose.elevation);
  const Vec3 d = render::pixelRay(f, k, px, py);
  const Vec3 lo(0, 0, 0), hi(6, 4, 3);
  float t = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 1e-9f) t = std::min(t, (hi[a] - pose.position[a]) / d[a]);
    if (d[a] < -1e-9f) t = std::min(t, (lo[a] - pose.position[a]) / d[a]);
  }
  return t;  // forward component of d is 1, so t is the z-depth
}

}  // namespace

TEST(BoxRoom, DepthAtCentreAndCornersIsAnalytic) {
  auto scene = boxRoom();
  auto r = render::makeRenderer(scene, {"embree", 2});
  const render::Intrinsics k{160, 120, float(M_PI) / 3.0f};
  const render::Vec3 cam(2.0f, 1.5f, 1.5f);
  for (int view = 0; view < render::kViews; ++view) {
    render::CameraPose pose{cam, render::viewHeading(view), render::viewElevation(view)};
    render::Frame f;
    r->render(pose, k, {}, f);
    const int xs[] = {0, k.width / 2, k.width - 1}, ys[] = {0, k.height / 2, k.height - 1};
    for (int x : xs)
      for (int y : ys) {
        const float expect = analyticDepth(pose, k, x + 0.5f, y + 0.5f);
        EXPECT_NEAR(f.depth.at(x, y), expect, 0.01f) << "view " << view << " pixel " << x << "," << y;
      }
  }
}

TEST(BoxRoom, CentreDepthFacingEachWall) {
  auto r = render::makeRenderer(boxRoom(), {"embree", 1});
  const render::Intrinsics k{64, 48, float(M_PI) / 3.0f};
  render::Frame f;
  // Heading 0 looks along +y: the wall y=4 is 2.5 m away from y=1.5.
  r->render({render::Vec3(2, 1.5f, 1.5f), 0.0f, 0.0f}, k, {}, f);
  EXPECT_NEAR(f.depth.at(32, 24), 2.5f, 0.05f);  // pixel centre is a hair off-axis
  // Heading 90 degrees looks along +x: wall x=6 is 4 m away.
  r->render({render::Vec3(2, 1.5f, 1.5f), float(M_PI) / 2, 0.0f}, k, {}, f);
  EXPECT_NEAR(f.depth.at(32, 24), 4.0f, 0.05f);
}
