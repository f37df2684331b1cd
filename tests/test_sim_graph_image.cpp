// The graph picture `emnav graph` and `emnav audit --plans` draw (sim/nav/graph_image.h), on a
// scene built for it: two storeys of rooms, the graph on the lower one in two components.
// --plans gives every storey a panel (the upper one has no node), rings the island's nodes red
// and outlines the rooms it is told are uncovered.
#include "sim/nav/graph_image.h"

#include "assets/scene_builder.h"
#include "render/color.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace emnav;
using assets::Vec3;

namespace {

assets::Scene twoStoreys() {
  assets::SceneBuilder b;
  const int m = b.addMaterial("grey", Vec3(0.6f, 0.6f, 0.6f));
  b.box(Vec3(0, 0, -0.2f), Vec3(8, 4, 0), m, b.addObject("floor", "floor"));
  b.box(Vec3(0, 0, 2.8f), Vec3(8, 4, 3.0f), m, b.addObject("upper", "floor"));
  b.box(Vec3(3.9f, 0, 0), Vec3(4.1f, 4, 2.8f), m, b.addObject("wall", "wall"));
  for (auto [name, x0, z] :
       {std::tuple{"west", 0.0f, 0.0f}, std::tuple{"east", 4.1f, 0.0f}, std::tuple{"loft", 0.0f, 3.0f}}) {
    assets::Region r;
    r.name = name;
    r.label = "bedroom";
    r.floor_z = z;
    r.level = z > 1 ? 1 : 0;
    r.polygon = {{x0, 0}, {x0 + 3.9f, 0}, {x0 + 3.9f, 4}, {x0, 4}};
    b.addRegion(r);
  }
  return b.build();
}

sim::NavGraph splitGraph() {
  std::vector<sim::NavNode> nodes;
  for (auto [x, y] : {std::pair{1.0f, 1.0f}, {2.5f, 2.5f}, {6.0f, 2.0f}}) {
    sim::NavNode n;
    n.id = "n" + std::to_string(nodes.size());
    n.position = Vec3(x, y, 1.5f);
    n.floor = 0;
    n.room = x < 4 ? 0 : 1;
    nodes.push_back(n);
  }
  return sim::NavGraph("split", nodes, {{0, 1}});
}

int pixelsOf(const render::ImageRGB& im, render::Rgb c) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < im.data.size(); i += 3)
    n += im.data[i] == c.r && im.data[i + 1] == c.g && im.data[i + 2] == c.b;
  return n;
}

}  // namespace

TEST(GraphImage, PlansGiveEveryStoreyAPanelAndMarkIslandsAndUncoveredRooms) {
  const assets::Scene scene = twoStoreys();
  const sim::NavGraph g = splitGraph();
  const render::Rgb red{220, 0, 0};
  const render::ImageRGB plain = sim::drawGraph(scene, g);
  EXPECT_EQ(pixelsOf(plain, red), 0);

  sim::GraphImageOptions opt;
  opt.by_component = true;
  for (const auto& r : scene.regions) opt.storeys.push_back(r.floor_z);
  const render::ImageRGB plans = sim::drawGraph(scene, g, opt);
  EXPECT_EQ(plans.width, 2 * plain.width) << "a panel for the storey without nodes";
  EXPECT_EQ(plans.height, plain.height);
  const int ringed = pixelsOf(plans, red);
  EXPECT_GT(ringed, 20) << "the island's node is ringed";

  opt.marked_rooms = {"loft"};
  const render::ImageRGB marked = sim::drawGraph(scene, g, opt);
  EXPECT_GT(pixelsOf(marked, red), ringed + 100) << "the uncovered room's outline";
}
