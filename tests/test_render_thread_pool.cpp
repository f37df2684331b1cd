// The persistent pool covers every index exactly once, survives many small loops, and lets
// several threads render with one Embree renderer at once with the same results as alone.
#include "assets/scene_builder.h"
#include "render/panorama.h"
#include "render/renderer.h"
#include "render/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace emnav;

TEST(ThreadPool, EveryIndexOnceAcrossManyLoops) {
  render::ThreadPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  for (int round = 0; round < 2000; ++round) {
    const std::size_t n = std::size_t(round % 37);
    std::vector<std::atomic<int>> seen(n);
    pool.parallelFor(
        n,
        [&](std::size_t i, int tid) {
          ASSERT_GE(tid, 0);
          ASSERT_LT(tid, 3);
          seen[i].fetch_add(1);
        },
        1 + std::size_t(round % 3));
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(seen[i].load(), 1) << "round " << round << " index " << i;
  }
}

TEST(ThreadPool, ConcurrentCallersAndNestedLoopsFinish) {
  render::ThreadPool pool(2);
  std::atomic<long> total{0};
  auto work = [&] {
    for (int k = 0; k < 200; ++k)
      pool.parallelFor(50, [&](std::size_t i, int) {
        // A nested loop on the same pool runs in the calling thread (the pool is busy).
        pool.parallelFor(3, [&](std::size_t, int) { total.fetch_add(1); });
        total.fetch_add(long(i));
      });
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  EXPECT_EQ(total.load(), 2L * 200 * (50 * 3 + 49 * 50 / 2));
}

TEST(ThreadPool, ConcurrentPanoramasMatchSerialOnes) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("m", assets::Vec3(0.6f, 0.5f, 0.4f));
  b.box(assets::Vec3(-3, -2, 0), assets::Vec3(4, 3, 2.8f), m, b.addObject("room", "wall"), true);
  for (int i = 0; i < 10; ++i)
    b.cylinder(assets::Vec3(-2.5f + 0.6f * i, 2.0f - 0.4f * i, 0), 0.15f, 1.0f + 0.1f * i, m,
               b.addObject("post" + std::to_string(i), "column"));
  auto r = render::makeRenderer(std::make_shared<const assets::Scene>(b.build()), {"embree", 2});
  const render::Intrinsics k{40, 30, float(M_PI) / 3.0f};
  const render::Vec3 p1(0, 0, 1.5f), p2(1, -1, 1.2f);
  const auto s1 = render::renderPanorama(*r, p1, k), s2 = render::renderPanorama(*r, p2, k);
  render::Panorama c1, c2;
  std::thread t1([&] {
    for (int i = 0; i < 5; ++i) c1 = render::renderPanorama(*r, p1, k);
  });
  std::thread t2([&] {
    for (int i = 0; i < 5; ++i) c2 = render::renderPanorama(*r, p2, k);
  });
  t1.join();
  t2.join();
  for (int v = 0; v < 36; ++v) {
    EXPECT_EQ(c1.views[std::size_t(v)].depth.data, s1.views[std::size_t(v)].depth.data) << v;
    EXPECT_EQ(c2.views[std::size_t(v)].object.data, s2.views[std::size_t(v)].object.data) << v;
    EXPECT_EQ(c2.views[std::size_t(v)].rgb.data, s2.views[std::size_t(v)].rgb.data) << v;
  }
}
