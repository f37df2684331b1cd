// The layout figures (sim/nav/layout_stats.h) on a plan built for them: living room | kitchen
// | hallway | bedroom in a row, 3 m each; a door between kitchen and hallway and between hallway
// and bedroom, none between living room and kitchen (an open plan: the graph walks across).
// An edge from the kitchen straight through the hallway into the bedroom (two doors in a line)
// links neither pair. An L-shaped room is no rectangle; stairs and a terrace are counted apart.
#include "sim/nav/layout_stats.h"

#include "assets/scene_builder.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace emnav;
using assets::Vec3;

namespace {

assets::Region room(const std::string& name, const std::string& label, std::vector<assets::Vec2> polygon) {
  assets::Region r;
  r.name = name, r.label = label, r.polygon = std::move(polygon);
  return r;
}

assets::Scene plan() {
  assets::SceneBuilder b;
  const int m = b.addMaterial("grey", Vec3(0.6f, 0.6f, 0.6f));
  b.box(Vec3(0, 0, -0.2f), Vec3(12, 4, 0), m, b.addObject("floor", "floor"));
  const char* labels[] = {"living room", "kitchen", "hallway", "bedroom"};
  for (int i = 0; i < 4; ++i) {
    const float x0 = 3.0f * float(i) + 0.05f, x1 = 3.0f * float(i + 1) - 0.05f;
    b.addRegion(room("r" + std::to_string(i), labels[i], {{x0, 0}, {x1, 0}, {x1, 4}, {x0, 4}}));
  }
  // An L: 3 x 3 less a 1.5 x 1.5 corner, behind the row; stairs and a terrace beside it.
  b.addRegion(room("study", "office", {{0, 5}, {3, 5}, {3, 6.5f}, {1.5f, 6.5f}, {1.5f, 8}, {0, 8}}));
  b.addRegion(room("stair", "stairs", {{4, 5}, {6, 5}, {6, 8}, {4, 8}}));
  b.addRegion(room("out", "terrace", {{7, 5}, {10, 5}, {10, 7}, {7, 7}}));
  for (float x : {6.0f, 9.0f})  // doors kitchen | hallway and hallway | bedroom
    b.box(Vec3(x - 0.05f, 1.5f, 0), Vec3(x + 0.05f, 2.4f, 2.0f), m, b.addObject("door", "door"));
  return b.build();
}

sim::NavGraph graph(const std::vector<std::pair<int, int>>& edges) {
  std::vector<sim::NavNode> nodes;
  for (float x : {1.5f, 4.5f, 7.5f, 10.5f}) {
    sim::NavNode n;
    n.id = "n" + std::to_string(nodes.size());
    n.position = Vec3(x, 1.95f, 1.5f);
    nodes.push_back(n);
  }
  return sim::NavGraph("row", nodes, edges);
}

}  // namespace

TEST(LayoutStats, OpenLinksDoorsShapesAndStoreys) {
  const assets::Scene s = plan();
  // living-kitchen (no door: open), kitchen-hallway, hallway-bedroom (doors), kitchen-bedroom
  // (straight through the hallway: no link).
  const sim::LayoutStats st = sim::layoutStats(s, graph({{0, 1}, {1, 2}, {2, 3}, {1, 3}}));
  ASSERT_EQ(st.rooms.size(), 5u) << "the row and the study; stairs and terrace apart";
  EXPECT_EQ(st.stairs_rooms, 1);
  EXPECT_EQ(st.outdoor_rooms, 1);
  EXPECT_EQ(st.storeys, 1);
  EXPECT_TRUE(st.rooms[0].open_plan) << "living room";
  EXPECT_TRUE(st.rooms[1].open_plan) << "kitchen";
  EXPECT_FALSE(st.rooms[2].open_plan) << "hallway";
  EXPECT_FALSE(st.rooms[3].open_plan) << "bedroom: its link to the kitchen runs through the hallway";
  EXPECT_EQ(st.rooms[1].doors, 1) << "kitchen: the hallway's door";
  EXPECT_EQ(st.rooms[2].doors, 2);
  EXPECT_EQ(st.rooms[0].doors, 0);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(st.rooms[std::size_t(i)].rectangular) << i;
  EXPECT_FALSE(st.rooms[4].rectangular) << "the L";
  EXPECT_NEAR(st.rooms[4].area, 9.0 - 2.25, 1e-6);
  EXPECT_NEAR(st.open_plan_area, 2 * 2.9 * 4, 1e-4);
  // Without the graph walking from the living room into the kitchen, no open plan.
  const sim::LayoutStats closed = sim::layoutStats(s, graph({{1, 2}, {2, 3}}));
  EXPECT_EQ(closed.open_plan_area, 0.0);
}
