// Stairs found by geometry alone (sim/nav/stair_detection.h), on scenes built for the rule: a
// straight stair of solid steps, a U stair with a landing and a spiral of wedge treads, each from the ground floor up
// to the floor above through its opening, are found tread by tread; stepped shelving, whether
// it stops short of the floor above or runs up under it, is not a stair. And the FZK-Haus with
// its stair's name taken away is one graph as with it.
#include "sim/nav/stair_detection.h"

#include "assets/importer.h"
#include "assets/scene_builder.h"
#include "sim/nav/graph_audit.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using namespace emnav;
using assets::Vec3;

namespace {

constexpr float kStorey = 2.7f;

struct TwoFloors {
  assets::SceneBuilder b;
  int m = b.addMaterial("grey", Vec3(0.6f, 0.6f, 0.6f));
  int obj = b.addObject("things", "unknown");
  void box(float x0, float y0, float z0, float x1, float y1, float z1) {
    b.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), m, obj);
  }
  // Ground floor over [-3, 6] x [-3, 4]; the floor above the same less the opening
  // [ox0, ox1] x [oy0, oy1] (none when ox0 >= ox1).
  TwoFloors(float ox0, float oy0, float ox1, float oy1) {
    box(-3, -3, -0.2f, 6, 4, 0);
    if (ox0 >= ox1) {
      box(-3, -3, kStorey - 0.2f, 6, 4, kStorey);
      return;
    }
    box(-3, -3, kStorey - 0.2f, ox0, 4, kStorey);
    box(ox1, -3, kStorey - 0.2f, 6, 4, kStorey);
    box(ox0, -3, kStorey - 0.2f, ox1, oy0, kStorey);
    box(ox0, oy1, kStorey - 0.2f, ox1, 4, kStorey);
  }
  // Solid steps along +x from x0: n risers of kStorey / n, going g, y in [y0, y0 + w]; part
  // of object `steps` (the scene's "things" when -1).
  void straight(float x0, float y0, float w, int n, float g, int steps = -1) {
    for (int k = 1; k < n; ++k)
      b.box(Vec3(x0 + g * float(k - 1), y0, 0), Vec3(x0 + g * float(k), y0 + w, kStorey * float(k) / float(n)), m,
            steps < 0 ? obj : steps);
  }
};

int flagged(const assets::Scene& s) {
  int n = 0;
  for (bool f : sim::detectStairTreads(s)) n += f;
  return n;
}

}  // namespace

TEST(StairDetection, AStraightStairOfSolidStepsIsFoundTreadByTread) {
  // 15 risers of 0.18 m at 0.27 m going from x = 1: the 14 treads' tops (2 triangles each), the
  // last riser up to the floor above, whose opening ends where the top tread does.
  TwoFloors h(1.0f, 0.5f, 1.0f + 0.27f * 14, 1.5f);
  h.straight(1.0f, 0.5f, 1.0f, 15, 0.27f);
  EXPECT_EQ(flagged(h.b.build()), 28);
}

TEST(StairDetection, AUStairWithALandingIsFound) {
  // 7 risers along +x, a 1 x 2 m landing at the 8th, 6 risers back along -x beside the first
  // flight, the 15th up to the floor above: 14 treads and the landing (2 triangles each).
  TwoFloors h(1.27f, 0.5f, 3.89f, 2.5f);
  const float r = kStorey / 15.0f, g = 0.27f;
  for (int k = 1; k <= 7; ++k) h.box(1.0f + g * float(k - 1), 0.5f, 0, 1.0f + g * float(k), 1.5f, r * float(k));
  h.box(2.89f, 0.5f, 0, 3.89f, 2.5f, r * 8);
  for (int j = 1; j <= 6; ++j) h.box(2.89f - g * float(j), 1.5f, 0, 2.89f - g * float(j - 1), 2.5f, r * float(8 + j));
  EXPECT_EQ(flagged(h.b.build()), 28);
}

TEST(StairDetection, ASpiralStairIsFound) {
  // 15 wedges of 24 degrees round a post at the origin, radius 1 m, each 0.18 m above the last.
  TwoFloors h(-0.95f, -0.95f, 0.95f, 0.95f);  // the top tread reaches the opening's edge
  for (int k = 1; k < 15; ++k) {
    const float a0 = float(k - 1) * 24.0f * float(M_PI) / 180.0f, a1 = a0 + 24.0f * float(M_PI) / 180.0f;
    const float z = kStorey * float(k) / 15.0f;
    const Vec3 c(0, 0, z), p(std::cos(a0), std::sin(a0), 0), q(std::cos(a1), std::sin(a1), 0);
    h.b.triangle(c, c + p, c + q, h.m, h.obj);
  }
  EXPECT_EQ(flagged(h.b.build()), 14);
}

TEST(StairDetection, SteppedShelvingIsNoStair) {
  // Boards 0.2 m apart, 0.25 m deep, 1 m wide: up to 2.0 m (short of the floor above) and up
  // to 2.5 m, right under the floor above, which runs on over them.
  for (int boards : {10, 12}) {
    SCOPED_TRACE(boards);
    TwoFloors h(0, 0, 0, 0);
    for (int k = 1; k <= boards; ++k) {
      const float z = 2.5f * float(k) / 12.5f;
      h.box(2.0f + 0.25f * float(k - 1), 0.0f, z - 0.02f, 2.0f + 0.25f * float(k), 1.0f, z);
    }
    EXPECT_EQ(flagged(h.b.build()), 0);
  }
}

TEST(StairDetection, TheFzkHausStairIsFoundWithoutItsName) {
  const std::filesystem::path fzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";
  if (!std::filesystem::exists(fzk)) GTEST_SKIP() << fzk << " not installed (Debian assimp-testmodels)";
  assets::Scene scene = assets::loadScene(fzk);
  const int stairs = scene.categoryId("stairs");
  ASSERT_GT(stairs, 0);
  scene.categories[std::size_t(stairs)] = "object";  // a mesh that names nothing
  EXPECT_GE(flagged(scene), 15 * 2) << "its 15 winder treads";
  sim::GraphBuilderConfig cfg;
  cfg.scan = "fzk";
  sim::GraphBuildReport rep;
  const sim::NavGraph g = sim::buildNavGraph(scene, cfg, &rep);
  ASSERT_EQ(rep.levels.size(), 2u);
  EXPECT_EQ(g.componentCount(), 1) << "both storeys joined by the stair found";
}

// A stair the file names but draws with fewer, higher steps than were built (Allplan's IFC2x
// stairs: 0.35 m risers) is climbed at its drawn riser; the same geometry unnamed is no stair
// (its risers are above what codes allow), nor is a named one of 0.54 m risers.
TEST(StairDetection, AStairTheFileNamesIsClimbedAtTheRiserItIsDrawnWith) {
  auto build = [](int risers, const std::string& category) {
    const float g = 0.3f;
    TwoFloors h(1.0f, 0.5f, 1.0f + g * float(risers - 1), 1.5f);
    h.box(-3, -3, 2 * kStorey, 6, 4, 2 * kStorey + 0.2f);  // a roof: the upper floor is indoors
    h.straight(1.0f, 0.5f, 1.0f, risers, g, h.b.addObject("stair", category));
    return h.b.build();
  };
  auto graph = [](const assets::Scene& s) {
    sim::GraphBuilderConfig cfg;
    cfg.scan = "stair";
    sim::GraphBuildReport rep;
    const sim::NavGraph g = sim::buildNavGraph(s, cfg, &rep);
    EXPECT_EQ(rep.levels.size(), 2u);
    int upstairs = 0;
    for (const auto& n : g.nodes()) upstairs += n.floorPoint().z() > kStorey - 0.1f;
    EXPECT_GT(upstairs, 0);
    return g.componentCount();
  };
  const assets::Scene built = build(15, "stairs"), drawn = build(8, "stairs"), unnamed = build(8, "object"),
                      too_high = build(5, "stairs");
  EXPECT_EQ(sim::schematicStairRise(built), 0.0f) << "0.18 m risers: as built";
  EXPECT_NEAR(sim::schematicStairRise(drawn), 0.34f, 0.005f);
  EXPECT_EQ(sim::schematicStairRise(too_high), 0.0f);
  EXPECT_EQ(graph(built), 1);
  EXPECT_EQ(graph(drawn), 1) << "climbed at its drawn riser";
  EXPECT_EQ(flagged(unnamed), 0);
  EXPECT_EQ(graph(unnamed), 2);
  EXPECT_EQ(graph(too_high), 2);
}

// The audit names an island's cause by the stairs found too: a storey cut off over an unnamed
// stair is "no edge climbs the stairs", over none "the scene has no stairs".
TEST(StairDetection, TheAuditNamesTheCauseOfAStoreyCutOffByStairsFound) {
  std::vector<sim::NavNode> nodes;
  for (auto [x, z] : {std::pair{-2.0f, 0.0f}, {5.0f, 0.0f}, {-2.0f, kStorey}, {5.0f, kStorey}}) {
    sim::NavNode n;
    n.id = "n" + std::to_string(nodes.size());
    n.position = Vec3(x, 3.0f, z + 1.5f);
    n.floor = z > 1 ? 1 : 0;
    nodes.push_back(n);
  }
  const sim::NavGraph g("two", nodes, {{0, 1}, {2, 3}});
  TwoFloors stair(1.0f, 0.5f, 1.0f + 0.27f * 14, 1.5f);
  stair.straight(1.0f, 0.5f, 1.0f, 15, 0.27f);
  const auto with = sim::auditGraph(stair.b.build(), g);
  ASSERT_EQ(with.components.size(), 2u);
  EXPECT_EQ(with.components[1].reason, "a level of its own: no edge climbs the stairs to it");
  TwoFloors none(1.0f, 0.5f, 4.78f, 1.5f);
  EXPECT_EQ(sim::auditGraph(none.b.build(), g).components[1].reason, "a level of its own, and the scene has no stairs");
}

// A ramp (IfcRamp's category "ramp"; a slope of 1:6) is floor the agent walks up: a raised
// storey reached only by it is one graph with the ground floor.
TEST(StairDetection, ARampIsWalked) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("grey", Vec3(0.6f, 0.6f, 0.6f));
  const int walls = b.addObject("walls", "wall");
  b.box(Vec3(0, 0, -0.2f), Vec3(10, 4, 0), m, b.addObject("floor", "floor"));
  b.box(Vec3(0, 0, 3.5f), Vec3(10, 4, 3.7f), m, b.addObject("ceiling", "ceiling"));
  for (auto [x0, y0, x1, y1] :
       {std::array<float, 4>{-0.1f, -0.1f, 10.1f, 0}, {-0.1f, 4, 10.1f, 4.1f}, {-0.1f, 0, 0, 4}, {10, 0, 10.1f, 4}})
    b.box(Vec3(x0, y0, 0), Vec3(x1, y1, 3.5f), m, walls);
  b.box(Vec3(6, 0, 0), Vec3(10, 4, 1.0f), m, b.addObject("platform", "slab"));  // 1 m up: no step
  const int ramp = b.addObject("ramp", "ramp");
  b.quad(Vec3(0, 0, 0.001f), Vec3(6, 0, 1.0f), Vec3(6, 1.5f, 1.0f), Vec3(0, 1.5f, 0.001f), m, ramp);
  const assets::Scene scene = b.build();
  sim::GraphBuilderConfig cfg;
  cfg.scan = "ramp";
  sim::GraphBuildReport rep;
  const sim::NavGraph g = sim::buildNavGraph(scene, cfg, &rep);
  int high = 0, low = 0;
  for (const auto& n : g.nodes())
    (n.floorPoint().z() > 0.9f ? high : low) += n.floorPoint().x() > 6 || n.floorPoint().z() < 0.1f;
  EXPECT_GT(high, 0);
  EXPECT_GT(low, 0);
  EXPECT_EQ(g.componentCount(), 1) << "up the ramp";
}
