// The MatterSim-like Simulator: navigable locations (field of view, sorting, relative
// angles), discretized turning, moving, panoramic candidates, rendering the current view,
// and the real Matterport graphs.
#include "assets/core/error.h"
#include "assets/scene_builder.h"
#include "render/renderer.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/simulator.h"

#include <gtest/gtest.h>

#include "tests/support/nav_fixtures.h"

#include <cmath>
#include <filesystem>

using namespace emnav;
using namespace emnav::sim;
using emnav::test::testNode;

namespace {

// A star: "c" at the origin; "n" 2 m north (+y), "nne" at heading 20 deg, "e" east, "s"
// south, "w" west 3 m and 1 m higher.
NavGraphPtr star() {
  const float h20 = 20.0f * float(M_PI) / 180.0f;
  std::vector<NavNode> nodes = {
      testNode("c", 0, 0), testNode("n", 0, 2),  testNode("nne", 2 * std::sin(h20), 2 * std::cos(h20)),
      testNode("e", 2, 0), testNode("s", 0, -2), testNode("w", -3, 0, 2.5f)};
  return std::make_shared<const NavGraph>(
      "star", nodes, std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {1, 3}});
}

}  // namespace

TEST(Simulator, NavigableLocationsInViewSortedByAngle) {
  Simulator sim;
  sim.addScan(star());
  sim.newEpisode({"star"}, {"c"}, {0.0f}, {0.0f});
  const SimState& s = sim.getState()[0];
  EXPECT_EQ(s.scanId, "star");
  EXPECT_EQ(s.location.viewpointId, "c");
  EXPECT_EQ(s.step, 0);
  EXPECT_EQ(s.viewIndex, 12);
  // hfov of 640x480 at vfov 60 is 75.2 degrees: north and nne are in view, east is not.
  ASSERT_EQ(s.navigableLocations.size(), 3u);
  EXPECT_EQ(s.navigableLocations[0].viewpointId, "c");
  EXPECT_EQ(s.navigableLocations[1].viewpointId, "n");
  EXPECT_EQ(s.navigableLocations[2].viewpointId, "nne");
  EXPECT_NEAR(s.navigableLocations[2].rel_heading, 20.0 * M_PI / 180.0, 1e-5);
  EXPECT_NEAR(s.navigableLocations[2].rel_distance, 2.0, 1e-5);
  // Facing west (heading 270 deg): w is in view, 1 m up over 3 m.
  sim.newEpisode({"star"}, {"c"}, {float(3 * M_PI / 2)}, {0.0f});
  const SimState& w = sim.getState()[0];
  ASSERT_EQ(w.navigableLocations.size(), 2u);
  EXPECT_EQ(w.navigableLocations[1].viewpointId, "w");
  EXPECT_NEAR(w.navigableLocations[1].rel_heading, 0.0, 1e-5);
  EXPECT_NEAR(w.navigableLocations[1].rel_elevation, std::atan2(1.0, 3.0), 1e-5);
  EXPECT_NEAR(w.navigableLocations[1].rel_distance, std::sqrt(10.0), 1e-5);
  EXPECT_THROW(sim.newEpisode({"star"}, {"nope"}, {0.0f}, {0.0f}), Error);
  EXPECT_THROW(sim.newEpisode({"nope"}, {"c"}, {0.0f}, {0.0f}), Error);
}

TEST(Simulator, DiscretizedTurnsAndMoves) {
  Simulator sim;
  sim.addScan(star());
  sim.newEpisode({"star"}, {"c"}, {0.0f}, {0.0f});
  sim.makeAction({0}, {1.0f}, {0.0f});  // turn right 30 degrees
  EXPECT_NEAR(sim.getState()[0].heading, M_PI / 6, 1e-6);
  EXPECT_EQ(sim.getState()[0].viewIndex, 13);
  EXPECT_EQ(sim.getState()[0].step, 1);
  sim.makeAction({0}, {0.0f}, {1.0f});
  sim.makeAction({0}, {0.0f}, {1.0f});  // clamped at +30
  EXPECT_NEAR(sim.getState()[0].elevation, M_PI / 6, 1e-6);
  EXPECT_EQ(sim.getState()[0].viewIndex, 25);
  sim.makeAction({0}, {-1.0f}, {-1.0f});
  sim.makeAction({0}, {-1.0f}, {0.0f});  // heading wraps to 330
  EXPECT_NEAR(sim.getState()[0].heading, 11 * M_PI / 6, 1e-5);
  EXPECT_EQ(sim.getState()[0].viewIndex, 23);
  // Move to the first navigable location (north is nearest the centre at -30 deg); the
  // absolute heading is kept.
  ASSERT_GE(sim.getState()[0].navigableLocations.size(), 2u);
  EXPECT_EQ(sim.getState()[0].navigableLocations[1].viewpointId, "n");
  sim.makeAction({1}, {0.0f}, {0.0f});
  EXPECT_EQ(sim.getState()[0].location.viewpointId, "n");
  EXPECT_EQ(sim.getState()[0].step, 6);
  EXPECT_NEAR(sim.getState()[0].heading, 11 * M_PI / 6, 1e-5);
  EXPECT_THROW(sim.makeAction({9}, {0.0f}, {0.0f}), Error);
  EXPECT_THROW(sim.makeAction({0, 0}, {0.0f, 0.0f}, {0.0f, 0.0f}), Error);
}

TEST(Simulator, TwelveRightTurnsComeBackToHeadingZero) {
  // Summing float 30-degree steps drifted to 2pi - 5e-7 instead of 0 (MatterSim: [0, 2pi)).
  Simulator sim;
  sim.addScan(star());
  sim.newEpisode({"star"}, {"c"}, {0.0f}, {float(-M_PI / 6)});
  for (int ix = 1; ix <= 36; ++ix) {
    sim.makeAction({0}, {1.0f}, {ix % 12 == 0 ? 1.0f : 0.0f});
    const SimState& s = sim.getState()[0];
    EXPECT_FLOAT_EQ(s.heading, float(ix % 12) * float(M_PI / 6)) << ix;
    if (ix < 36) {
      EXPECT_EQ(s.viewIndex, ix) << ix;
    }
  }
}

TEST(Simulator, PanoramicCandidatesAndAllNeighbours) {
  SimulatorConfig cfg;
  cfg.navigable_in_view_only = false;
  cfg.batch_size = 2;
  Simulator sim(cfg);
  sim.addScan(star());
  sim.newEpisode({"star", "star"}, {"c", "e"}, {float(M_PI / 2), 0.0f}, {0.0f, 0.0f});
  const auto& st = sim.getState();
  ASSERT_EQ(st[0].navigableLocations.size(), 6u);               // all five neighbours
  EXPECT_EQ(st[0].navigableLocations[1].viewpointId, "e");      // straight ahead
  EXPECT_EQ(st[0].navigableLocations.back().viewpointId, "w");  // behind, farthest angle
  EXPECT_EQ(st[1].navigableLocations.size(), 3u);               // e: c and n
  std::map<std::string, int> point;
  for (const auto& c : sim.candidates(0)) point[c.viewpointId] = c.pointId;
  EXPECT_EQ(point["n"], 12);
  EXPECT_EQ(point["e"], 15);
  EXPECT_EQ(point["s"], 18);
  EXPECT_EQ(point["w"], 33);    // 18.4 degrees up is nearer +30 than 0
  EXPECT_EQ(point["nne"], 13);  // 20 deg: nearer 30 than 0
}

TEST(Simulator, RendersTheCurrentView) {
  // A 6 x 6 m box room; the camera at its centre facing +x sees the wall 3 m away.
  assets::SceneBuilder b;
  b.box(Vec3(-3, -3, 0), Vec3(3, 3, 2.7f), b.addMaterial("w", Vec3(0.8f, 0.8f, 0.8f)), b.addObject("room", "wall"),
        true);
  auto scene = std::make_shared<const assets::Scene>(b.build());
  SimulatorConfig cfg;
  cfg.render = true;
  cfg.camera.width = 64, cfg.camera.height = 48;
  Simulator sim(cfg);
  sim.addScan(std::make_shared<const NavGraph>("box", std::vector<NavNode>{testNode("o", 0, 0)},
                                               std::vector<std::pair<int, int>>{}),
              render::makeRenderer(scene));
  sim.newEpisode({"box"}, {"o"}, {float(M_PI / 2)}, {0.0f});
  const SimState& s = sim.getState()[0];
  ASSERT_EQ(s.view.depth.width, 64);
  EXPECT_NEAR(s.view.depth.at(32, 24), 3.0f, 0.01f);
  EXPECT_GT(s.view.rgb.at(32, 24, 0), 0);
  auto pano = sim.panorama(0, cfg.camera, {render::kDepth, false});
  ASSERT_EQ(pano.views.size(), 36u);
  EXPECT_NEAR(pano.views[12].depth.at(32, 24), 3.0f, 0.01f);  // heading 0 faces +y
}

TEST(Simulator, MatterportGraphNeighbours) {
  const auto dir = std::filesystem::path(EMNAV_SHARED_DATA) / "mp3d" / "connectivity";
  if (!std::filesystem::exists(dir / "17DRP5sb8fy_connectivity.json"))
    GTEST_SKIP() << "no Matterport graphs at " << dir;
  auto graphs = loadGraphs(dir, {"17DRP5sb8fy"});
  SimulatorConfig cfg;
  cfg.navigable_in_view_only = false;
  Simulator sim(cfg);
  sim.addScan(graphs.at("17DRP5sb8fy"));
  const auto& g = *graphs.at("17DRP5sb8fy");
  for (int i = 0; i < g.size(); ++i) {
    sim.newEpisode({g.scan()}, {g.node(i).id}, {0.0f}, {0.0f});
    const auto& nav = sim.getState()[0].navigableLocations;
    ASSERT_EQ(nav.size(), g.neighbors(i).size() + 1);
    for (std::size_t k = 1; k < nav.size(); ++k) {
      EXPECT_TRUE(g.adjacent(i, nav[k].node));
      EXPECT_NEAR(nav[k].rel_distance, g.euclidean(i, nav[k].node), 1e-5);
    }
  }
}
