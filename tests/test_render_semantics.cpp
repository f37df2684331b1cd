// The semantic id at a pixel is the object the depth says is there: boxes at known distances
// in a room; for every pixel of every view, the point reconstructed from the depth lies on
// the object whose id is at that pixel, and the boxes appear where they were put.
#include "assets/scene_builder.h"
#include "render/panorama.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav;
using assets::Vec3;

namespace {

struct Placed {
  int id;
  float heading;   // view heading that faces it
  float distance;  // from the camera to its front face
};

}  // namespace

TEST(Semantics, IdAtEveryPixelIsTheObjectAtTheDepth) {
  assets::SceneBuilder b;
  const int grey = b.addMaterial("grey", Vec3(0.7f, 0.7f, 0.7f));
  const int red = b.addMaterial("red", Vec3(0.9f, 0.1f, 0.1f));
  const int room_id = b.addObject("room", "wall");
  b.box(Vec3(-8, -8, 0), Vec3(8, 8, 3), grey, room_id, true);
  assets::Region reg;
  reg.label = "hall";
  reg.name = "hall_0";
  reg.polygon = {{-8, -8}, {8, -8}, {8, 8}, {-8, 8}};
  reg.height = 3.0f;
  const int region = b.addRegion(reg);
  // Camera at (0, 0, 1.5). Boxes 0.6 m wide, 1 m tall (z 1..2), front faces at known distances.
  std::vector<Placed> placed;
  const float dists[] = {1.5f, 2.5f, 4.0f, 6.0f};
  for (int i = 0; i < 4; ++i) {
    const float d = dists[i];
    const int id = b.addObject("box" + std::to_string(i), i % 2 ? "cabinet" : "table");
    // Headings 0 (+y), 90 (+x), 180 (-y), 270 (-x).
    if (i == 0) b.box(Vec3(-0.3f, d, 1), Vec3(0.3f, d + 0.5f, 2), red, id);
    if (i == 1) b.box(Vec3(d, -0.3f, 1), Vec3(d + 0.5f, 0.3f, 2), red, id);
    if (i == 2) b.box(Vec3(-0.3f, -d - 0.5f, 1), Vec3(0.3f, -d, 2), red, id);
    if (i == 3) b.box(Vec3(-d - 0.5f, -0.3f, 1), Vec3(-d, 0.3f, 2), red, id);
    placed.push_back({id, float(i) * float(M_PI) / 2.0f, d});
  }
  auto scene = std::make_shared<const assets::Scene>(b.build());
  auto r = render::makeRenderer(scene, {"embree", 2});
  const render::Intrinsics k{64, 48, float(M_PI) / 3.0f};
  const render::Vec3 cam(0, 0, 1.5f);
  const render::Panorama pano = render::renderPanorama(*r, cam, k);

  int checked = 0;
  for (int v = 0; v < 36; ++v) {
    const render::Frame& f = pano.views[std::size_t(v)];
    const auto cf = render::CameraFrame::of(render::viewHeading(v), render::viewElevation(v));
    for (int y = 0; y < k.height; ++y)
      for (int x = 0; x < k.width; ++x) {
        const int obj = f.object.at(x, y);
        ASSERT_GT(obj, 0) << "closed room: every pixel hits something";
        const Vec3 p = cam + f.depth.at(x, y) * render::pixelRay(cf, k, x + 0.5f, y + 0.5f);
        assets::Aabb bb = scene->objects[std::size_t(obj - 1)].bounds;
        bb.min.array() -= 0.002f, bb.max.array() += 0.002f;
        ASSERT_TRUE((p.array() >= bb.min.array()).all() && (p.array() <= bb.max.array()).all())
            << "view " << v << " pixel " << x << "," << y << " object " << obj << " point " << p.transpose();
        if (obj == room_id) {
          // On the room's box: some coordinate is on a face.
          const bool on_face = std::abs(std::abs(p.x()) - 8) < 2e-3f || std::abs(std::abs(p.y()) - 8) < 2e-3f ||
                               std::abs(p.z()) < 2e-3f || std::abs(p.z() - 3) < 2e-3f;
          ASSERT_TRUE(on_face) << "view " << v << " pixel " << x << "," << y;
        }
        EXPECT_EQ(f.category.at(x, y), scene->objects[std::size_t(obj - 1)].category);
        EXPECT_EQ(f.region.at(x, y), scene->triangle_region[std::size_t(f.triangle.at(x, y) - 1)]);
        ++checked;
      }
  }
  EXPECT_EQ(checked, 36 * 64 * 48);
  // Each box is at the centre of the horizon view facing it, at its distance.
  for (const auto& pl : placed) {
    const int v = render::nearestView(pl.heading, 0.0f);
    const render::Frame& f = pano.views[std::size_t(v)];
    EXPECT_EQ(f.object.at(32, 24), pl.id);
    EXPECT_NEAR(f.depth.at(32, 24), pl.distance, 1e-3f);
    EXPECT_EQ(f.category.at(32, 24), scene->objects[std::size_t(pl.id - 1)].category);
  }
  // The room's walls belong to the hall region.
  EXPECT_EQ(pano.views[12].region.at(0, 0), region);
}

TEST(Semantics, OutputsCanBeSkippedAndMissesAreEmpty) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(0.5f, 0.5f, 0.5f));
  b.box(Vec3(-1, 2, -1), Vec3(1, 3, 1), m, b.addObject("box", "box"));
  auto r = render::makeRenderer(std::make_shared<const assets::Scene>(b.build()), {"embree", 1});
  const render::Intrinsics k{32, 32, float(M_PI) / 3.0f};
  render::Frame f;
  render::RenderOptions depth_only;
  depth_only.outputs = render::kDepth;
  r->render({render::Vec3(0, 0, 0), 0, 0}, k, depth_only, f);
  EXPECT_TRUE(f.rgb.empty());
  EXPECT_TRUE(f.object.empty());
  EXPECT_NEAR(f.depth.at(16, 16), 2.0f, 1e-3f);
  // Looking away: nothing is hit anywhere.
  r->render({render::Vec3(0, 0, 0), float(M_PI), 0}, k, {}, f);
  for (std::size_t i = 0; i < f.depth.data.size(); ++i) {
    EXPECT_EQ(f.depth.data[i], 0.0f);
    EXPECT_EQ(f.object.data[i], 0);
    EXPECT_EQ(f.region.data[i], -1);
    EXPECT_EQ(f.rgb.data[3 * i], 0);
  }
  // Reused buffers are fully overwritten: the box view again after the empty one.
  r->render({render::Vec3(0, 0, 0), 0, 0}, k, {}, f);
  EXPECT_EQ(f.object.at(16, 16), 1);
}
