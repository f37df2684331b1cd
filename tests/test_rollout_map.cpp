// The rollout's top-down map (world <-> pixel transform, markers where the nodes are, rooms
// filled, NDH goal rooms shaded) and the GIF encoder (read back with giflib's decoder).
#include "assets/core/error.h"
#include "sim/rollout/gif_writer.h"
#include "sim/rollout/topdown_map.h"
#include "support/asset_fixtures.h"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cstring>

namespace emnav {
namespace {

using sim::NavNode;
using sim::Vec3;

sim::NavGraphPtr twoRoomGraph() {
  // Rooms of testkit::twoRoomScene: bedroom [0,4]x[0,3] (region 0), dining room [4,8]x[0,3] (1).
  const float xy[5][2] = {{1.0f, 2.6f}, {3.0f, 2.6f}, {5.0f, 2.6f}, {7.0f, 2.6f}, {3.0f, 1.0f}};
  std::vector<NavNode> nodes;
  for (int i = 0; i < 5; ++i) {
    NavNode n;
    n.id = "vp" + std::to_string(i);
    n.position = Vec3(xy[i][0], xy[i][1], 1.5f);
    n.floor = 0;
    n.room = xy[i][0] < 4 ? 0 : 1;
    nodes.push_back(n);
  }
  return std::make_shared<const sim::NavGraph>("house", nodes,
                                               std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {1, 4}});
}

render::Rgb pixelAt(const render::ImageRGB& im, const render::Vec2& p) {
  const auto* q = im.pixel(int(p.x()), int(p.y()));
  return {q[0], q[1], q[2]};
}

TEST(RolloutMap, TransformRoundTripsAndMarkersSitOnTheNodes) {
  const assets::Scene scene = testkit::twoRoomScene();
  const auto g = twoRoomGraph();
  const sim::TopDownMap map(scene, g, 240, 200);
  ASSERT_EQ(map.width(), 240);
  ASSERT_EQ(map.height(), 200);
  const auto& T = map.transform();
  for (const auto& n : g->nodes()) {
    const render::Vec2 w(n.position.x(), n.position.y());
    const render::Vec2 p = T.toPixel(w);
    EXPECT_GE(p.x(), 0);
    EXPECT_LT(p.x(), 240);
    EXPECT_GE(p.y(), 0);
    EXPECT_LT(p.y(), 200);
    EXPECT_NEAR((T.toWorld(p) - w).norm(), 0.0f, 1e-4f) << n.id;
  }
  // The scene box [0,8]x[0,3] plus 0.5 m fits the width: 9 m over 240 - 16 px.
  EXPECT_NEAR(T.scale(), (240.0f - 16.0f) / 9.0f, 1e-3f);
  // +y in the world is up in the image.
  EXPECT_LT(T.toPixel(1.0f, 2.6f).y(), T.toPixel(3.0f, 1.0f).y());

  sim::MapOverlay o;
  o.reference = {0, 1, 2, 3};
  o.agent = {0, 1, 2};
  o.start = 0;
  o.goal = 3;
  o.current = 2;
  o.position = g->node(2).position;
  o.heading = float(M_PI / 2);
  const render::ImageRGB im = map.draw(o);
  EXPECT_EQ(pixelAt(im, T.toPixel(1.0f, 2.6f)), sim::map_colors::kStart);
  EXPECT_EQ(pixelAt(im, T.toPixel(7.0f, 2.6f)), sim::map_colors::kGoal);
  // A node off the paths is only faint grey; the room under it is filled (not white).
  const render::Rgb room = pixelAt(im, T.toPixel(0.5f, 0.5f));
  EXPECT_NE(room, render::colors::kWhite);
  const render::Rgb off = pixelAt(im, T.toPixel(3.0f, 1.0f));
  EXPECT_NE(off, sim::map_colors::kStart);
  EXPECT_NE(off, sim::map_colors::kGoal);
  // The agent's current node carries its ring, not a start/goal disc: its centre is the
  // path colour blended with the ring's heading arrow (blue dominates).
  const render::Rgb cur = pixelAt(im, T.toPixel(5.0f, 2.6f));
  EXPECT_GT(int(cur.b), int(cur.r));
}

TEST(RolloutMap, NdhGoalRoomIsShaded) {
  const assets::Scene scene = testkit::twoRoomScene();
  const auto g = twoRoomGraph();
  const sim::TopDownMap map(scene, g, 240, 200);
  sim::MapOverlay plain, ndh;
  plain.start = ndh.start = 0;
  ndh.goal_region = {2, 3};  // both in the dining room
  const render::ImageRGB a = map.draw(plain), b = map.draw(ndh);
  const render::Vec2 in_goal = map.transform().toPixel(6.0f, 0.5f), outside = map.transform().toPixel(2.0f, 0.5f);
  const render::Rgb ga = pixelAt(a, in_goal), gb = pixelAt(b, in_goal);
  EXPECT_GT(int(gb.r) - int(gb.g), int(ga.r) - int(ga.g) + 20) << "the goal room turns red";
  EXPECT_EQ(pixelAt(a, outside), pixelAt(b, outside)) << "other rooms unchanged";
}

int readGifMem(GifFileType* gif, GifByteType* buf, int n) {
  auto* s = static_cast<std::pair<const std::string*, std::size_t>*>(gif->UserData);
  const int k = int(std::min<std::size_t>(std::size_t(n), s->first->size() - s->second));
  std::memcpy(buf, s->first->data() + s->second, std::size_t(k));
  s->second += std::size_t(k);
  return k;
}

TEST(RolloutGif, FramesDecodeWithThePalette) {
  render::ImageRGB a(20, 10, 3, 0), b(20, 10, 3, 255);
  for (int x = 0; x < 10; ++x) a.at(x, 3, 0) = 255;  // a red run on row 3 of frame 0
  const std::string bytes = sim::encodeGif({a, b}, 50);
  ASSERT_EQ(bytes.substr(0, 6), "GIF89a");
  std::pair<const std::string*, std::size_t> src{&bytes, 0};
  int err = 0;
  GifFileType* gif = DGifOpen(&src, readGifMem, &err);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->SWidth, 20);
  EXPECT_EQ(gif->SHeight, 10);
  ASSERT_EQ(gif->ImageCount, 2);
  const ColorMapObject* pal = gif->SColorMap;
  ASSERT_NE(pal, nullptr);
  auto colour = [&](int frame, int x, int y) {
    const GifColorType c = pal->Colors[gif->SavedImages[frame].RasterBits[y * 20 + x]];
    return render::Rgb{c.Red, c.Green, c.Blue};
  };
  EXPECT_EQ(colour(0, 2, 3), (render::Rgb{255, 0, 0}));
  EXPECT_EQ(colour(0, 15, 3), (render::Rgb{0, 0, 0}));
  EXPECT_EQ(colour(1, 7, 7), (render::Rgb{255, 255, 255}));
  DGifCloseFile(gif, &err);
  EXPECT_THROW(sim::encodeGif({a, render::ImageRGB(5, 5, 3)}), Error);
}

}  // namespace
}  // namespace emnav
