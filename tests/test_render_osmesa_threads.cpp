// The OSMesa backend's context pool: renderViews over 2 threads and render() called from
// several threads at once give exactly the images of one thread.
#include "assets/scene_builder.h"
#include "render/osmesa_renderer.h"
#include "render/panorama.h"

#include <gtest/gtest.h>

#include <set>
#include <thread>

using namespace emnav;
using assets::Vec3;

namespace {

assets::ScenePtr room() {
  assets::SceneBuilder b;
  b.box(Vec3(0, 0, 0), Vec3(5, 4, 3), b.addMaterial("wall", Vec3(0.8f, 0.7f, 0.6f)), b.addObject("room", "wall"), true);
  b.box(Vec3(1, 1, 0), Vec3(2, 1.6f, 0.8f), b.addMaterial("red", Vec3(0.8f, 0.1f, 0.1f)),
        b.addObject("table", "table"));
  b.cylinder(Vec3(3.5f, 2.5f, 0), 0.3f, 1.8f, b.addMaterial("blue", Vec3(0.1f, 0.2f, 0.8f)), b.addObject("bin", "bin"));
  return std::make_shared<const assets::Scene>(b.build());
}

void expectSame(const render::Frame& a, const render::Frame& b, const std::string& what) {
  EXPECT_EQ(a.rgb.data, b.rgb.data) << what;
  EXPECT_EQ(a.depth.data, b.depth.data) << what;
  EXPECT_EQ(a.triangle.data, b.triangle.data) << what;
  EXPECT_EQ(a.object.data, b.object.data) << what;
}

}  // namespace

TEST(OsmesaThreads, TwoContextsGiveTheSamePanorama) {
  auto scene = room();
  auto one = render::makeOsmesaRenderer(scene, 1);
  auto two = render::makeOsmesaRenderer(scene, 2);
  const render::Intrinsics k{64, 48, float(M_PI) / 3.0f};
  const auto pa = render::renderPanorama(*one, Vec3(2.5f, 2, 1.5f), k);
  const auto pb = render::renderPanorama(*two, Vec3(2.5f, 2, 1.5f), k);
  ASSERT_EQ(pa.views.size(), 36u);
  ASSERT_EQ(pb.views.size(), 36u);
  for (int v = 0; v < 36; ++v)
    expectSame(pa.views[std::size_t(v)], pb.views[std::size_t(v)], "view " + std::to_string(v));
  // Not a blank image: the table and the bin are both visible somewhere.
  std::set<int> seen;
  for (const auto& f : pa.views) seen.insert(f.object.data.begin(), f.object.data.end());
  EXPECT_TRUE(seen.count(1) && seen.count(2) && seen.count(3));
}

TEST(OsmesaThreads, ConcurrentRenderCallsMatchSerial) {
  auto r = render::makeOsmesaRenderer(room(), 1);
  const render::Intrinsics k{48, 36, float(M_PI) / 3.0f};
  const auto poses = render::panoramaPoses(Vec3(3, 1.5f, 1.2f));
  std::vector<render::Frame> serial(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) r->render(poses[i], k, {}, serial[i]);
  // Three threads, each rendering every view (in different orders: strides coprime to 36),
  // at the same time.
  std::vector<std::vector<render::Frame>> got(3, std::vector<render::Frame>(poses.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t j = 0; j < poses.size(); ++j) {
        const std::size_t stride[3] = {1, 5, 7};
        const std::size_t i = (j * stride[t] + std::size_t(t)) % poses.size();
        r->render(poses[i], k, {}, got[std::size_t(t)][i]);
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 3; ++t)
    for (std::size_t i = 0; i < poses.size(); ++i)
      expectSame(serial[i], got[std::size_t(t)][i], "thread " + std::to_string(t) + " view " + std::to_string(i));
}

TEST(OsmesaThreads, OutputsSubsetsAndSizeChanges) {
  // Depth-only and RGB-only renders, and a size change between calls on one context.
  auto r = render::makeOsmesaRenderer(room(), 1);
  const render::CameraPose pose{Vec3(2.5f, 0.5f, 1.5f), 0.0f, 0.0f};  // facing +y, wall at y = 4
  render::Frame full, depth_only, rgb_only;
  r->render(pose, {80, 60, float(M_PI) / 3.0f}, {}, full);
  r->render(pose, {40, 30, float(M_PI) / 3.0f}, {render::kDepth, true}, depth_only);
  r->render(pose, {80, 60, float(M_PI) / 3.0f}, {render::kRGB, true}, rgb_only);
  EXPECT_TRUE(depth_only.rgb.empty());
  EXPECT_TRUE(depth_only.object.empty());
  EXPECT_EQ(depth_only.depth.width, 40);
  EXPECT_NEAR(depth_only.depth.at(20, 15), 3.5f, 0.02f);
  EXPECT_TRUE(rgb_only.depth.empty());
  EXPECT_EQ(rgb_only.rgb.data, full.rgb.data);
}
