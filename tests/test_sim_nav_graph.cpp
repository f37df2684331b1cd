// NavGraph and the Matterport connectivity format: hand-built graphs with known distances,
// the 90 real Matterport graphs (node/edge counts of the official rule) and an independent
// Dijkstra over one real scan.
#include "assets/core/error.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"

#include <gtest/gtest.h>

#include "tests/support/nav_fixtures.h"

#include <nlohmann/json.hpp>
#include "tests/support/reference_dijkstra.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <queue>

using namespace emnav;
using namespace emnav::sim;
using emnav::test::testNode;
namespace fs = std::filesystem;

namespace {

// A 3-4-5 triangle plus a detour and an isolated node.
NavGraph smallGraph() {
  std::vector<NavNode> nodes = {testNode("a", 0, 0), testNode("b", 3, 0), testNode("c", 3, 4), testNode("d", 0, 4),
                                testNode("lone", 50, 50)};
  return NavGraph("small", nodes, {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {3, 0}, {1, 1}});
}

using emnav::test::dijkstra;

const fs::path kConnectivity = fs::path(EMNAV_SHARED_DATA) / "mp3d" / "connectivity";

}  // namespace

TEST(NavGraph, DistancesPathsAndHeadings) {
  NavGraph g = smallGraph();
  EXPECT_EQ(g.size(), 5);
  EXPECT_EQ(g.edges().size(), 4u);              // duplicates and the self loop merged/dropped
  EXPECT_FLOAT_EQ(g.distance("a", "c"), 7.0f);  // a-b-c (3+4) ties a-d-c (4+3)
  EXPECT_FLOAT_EQ(g.distance("b", "d"), 7.0f);
  EXPECT_FLOAT_EQ(g.distance("a", "b"), 3.0f);
  EXPECT_EQ(g.distance("a", "lone"), kUnreachable);
  EXPECT_TRUE(g.shortestPath(0, 4).empty());
  auto p = g.shortestPath("a", "c");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.front(), "a");
  EXPECT_EQ(p.back(), "c");
  EXPECT_FLOAT_EQ(g.pathLength(g.shortestPath(0, 2)), 7.0f);
  EXPECT_EQ(g.shortestPath(1, 1), std::vector<int>{1});
  EXPECT_EQ(g.nextHop(0, 1), 1);
  EXPECT_EQ(g.componentCount(), 2);
  EXPECT_NE(g.component(0), g.component(4));
  EXPECT_TRUE(g.adjacent(0, 3));
  EXPECT_FALSE(g.adjacent(0, 2));
  // MatterSim headings: clockwise from +y.
  EXPECT_NEAR(g.heading(0, 1), M_PI / 2, 1e-6);  // a -> b is +x
  EXPECT_NEAR(g.heading(0, 3), 0.0, 1e-6);       // a -> d is +y
  EXPECT_NEAR(g.heading(1, 0), 3 * M_PI / 2, 1e-6);
  EXPECT_NEAR(g.heading(3, 0), M_PI, 1e-6);
  EXPECT_NEAR(elevationTo(Vec3(0, 0, 0), Vec3(1, 0, 1)), M_PI / 4, 1e-6);
  EXPECT_NEAR(wrapAngle(float(3 * M_PI / 2)), -M_PI / 2, 1e-6);
  EXPECT_EQ(g.nearest(Vec3(2.9f, 3.5f, 1.5f)), 2);
  EXPECT_NEAR(g.meanDegree(), 8.0 / 5.0, 1e-9);
  EXPECT_NEAR(g.meanEdgeLength(), 3.5, 1e-6);
}

TEST(NavGraph, UnknownIdIsAClearError) {
  NavGraph g = smallGraph();
  EXPECT_EQ(g.find("zzz"), -1);
  try {
    g.index("zzz");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("small"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("zzz"), std::string::npos);
  }
  EXPECT_THROW(NavGraph("dup", {testNode("x", 0, 0), testNode("x", 1, 0)}, {}), Error);
  EXPECT_THROW(NavGraph("bad", {testNode("x", 0, 0)}, {{0, 3}}), Error);
}

TEST(Connectivity, RoundTripWithSidecar) {
  std::vector<NavNode> nodes = {testNode("a", 0, 0), testNode("b", 2, 0), testNode("c", 2, 2)};
  nodes[0].room = 3, nodes[0].floor = 0;
  nodes[2].room = 1, nodes[2].floor = 1;
  NavGraph g("house_7", nodes, {{0, 1}, {1, 2}});
  const fs::path dir = fs::temp_directory_path() / "emnav_test_connectivity";
  fs::remove_all(dir);
  GraphSidecar extras;
  extras.scene = "house.glb";
  extras.params = {{"spacing", 2.25}};
  extras.rooms = {{1, "kitchen_1", "kitchen", 1}};
  writeGraph(g, dir, extras);
  ASSERT_TRUE(fs::exists(dir / "house_7_connectivity.json"));
  ASSERT_TRUE(fs::exists(dir / "house_7_graph.json"));
  GraphSidecar back;
  NavGraph r = readConnectivity(dir / "house_7_connectivity.json", &back);
  EXPECT_EQ(r.scan(), "house_7");
  ASSERT_EQ(r.size(), 3);
  EXPECT_EQ(r.edges().size(), 2u);
  EXPECT_EQ(r.node(r.index("a")).room, 3);
  EXPECT_EQ(r.node(r.index("c")).floor, 1);
  EXPECT_FLOAT_EQ(r.distance("a", "c"), 4.0f);
  EXPECT_TRUE(r.node(0).pose.isApprox(g.node(0).pose));
  EXPECT_EQ(back.scene, "house.glb");
  EXPECT_DOUBLE_EQ(back.params["spacing"].get<double>(), 2.25);
  ASSERT_EQ(back.rooms.size(), 1u);
  EXPECT_EQ(back.rooms[0].name, "kitchen_1");
  // Camera pose: looking along +y (camera z axis), camera y axis pointing down.
  EXPECT_TRUE((r.node(0).pose.block<3, 1>(0, 2).isApprox(Eigen::Vector3f(0, 1, 0))));
  EXPECT_TRUE((r.node(0).pose.block<3, 1>(0, 1).isApprox(Eigen::Vector3f(0, 0, -1))));
  auto all = loadGraphs(dir);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all.begin()->first, "house_7");
  EXPECT_THROW(loadGraphs(dir, {"nope"}), Error);
  fs::remove_all(dir);
}

TEST(Connectivity, OfficialNodeRuleAndErrors) {
  // v0 and v1 linked; v2 included but unlinked; v3 linked to v0 but not included.
  auto entry = [](const std::string& id, float x, bool inc, std::vector<bool> unob) {
    std::vector<float> pose = {1, 0, 0, x, 0, 1, 0, 0, 0, 0, 1, 1.5f, 0, 0, 0, 1};
    return nlohmann::json{{"image_id", id},  {"pose", pose},         {"included", inc},
                          {"visible", unob}, {"unobstructed", unob}, {"height", 1.5}};
  };
  nlohmann::json j = {
      entry("v0", 0, true, {false, true, false, true}), entry("v1", 2, true, {true, false, false, false}),
      entry("v2", 4, true, {false, false, false, false}), entry("v3", 6, false, {true, false, false, false})};
  NavGraph g = parseConnectivity(j, "mem.json", "mem");
  EXPECT_EQ(g.size(), 2);
  EXPECT_EQ(g.edges().size(), 1u);
  EXPECT_FALSE(g.contains("v2"));
  EXPECT_FALSE(g.contains("v3"));
  nlohmann::json bad = j;
  bad[1]["pose"] = {1, 2, 3};
  try {
    parseConnectivity(bad, "mem.json", "mem");
    FAIL();
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("mem.json: entry 1 (v1)"), std::string::npos) << w;
    EXPECT_NE(w.find("pose"), std::string::npos) << w;
  }
  bad = j;
  bad[2].erase("unobstructed");
  EXPECT_THROW(parseConnectivity(bad, "mem.json", "mem"), Error);
}

TEST(Connectivity, AllMatterportGraphs) {
  if (!fs::is_directory(kConnectivity)) GTEST_SKIP() << "no Matterport graphs at " << kConnectivity;
  auto graphs = loadGraphs(kConnectivity);
  std::size_t nodes = 0, edges = 0;
  for (const auto& [scan, g] : graphs) nodes += g->size(), edges += g->edges().size();
  EXPECT_EQ(graphs.size(), 90u);
  EXPECT_EQ(nodes, 10559u);
  EXPECT_EQ(edges, 21468u);
}

TEST(Connectivity, MatterportShortestDistancesMatchIndependentDijkstra) {
  const fs::path file = kConnectivity / "17DRP5sb8fy_connectivity.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no " << file;
  NavGraph g = readConnectivity(file);
  // Independent reading of the raw JSON with the official rule and edge weights.
  nlohmann::json j;
  std::ifstream(file) >> j;
  std::map<int, int> idx;
  std::vector<std::tuple<int, int, double>> edges;
  auto pos = [&](int i, int k) { return j[i]["pose"][k].get<double>(); };
  for (int i = 0; i < int(j.size()); ++i)
    for (int k = 0; k < int(j.size()); ++k)
      if (j[i]["included"].get<bool>() && j[k]["included"].get<bool>() && j[i]["unobstructed"][k].get<bool>()) {
        if (!idx.count(i)) idx.emplace(i, int(idx.size()));
        if (!idx.count(k)) idx.emplace(k, int(idx.size()));
        if (i < k)
          edges.emplace_back(idx[i], idx[k],
                             std::sqrt(std::pow(pos(i, 3) - pos(k, 3), 2) + std::pow(pos(i, 7) - pos(k, 7), 2) +
                                       std::pow(pos(i, 11) - pos(k, 11), 2)));
      }
  ASSERT_EQ(int(idx.size()), g.size());
  std::vector<std::string> ids(idx.size());
  for (auto [raw, k] : idx) ids[k] = j[raw]["image_id"].get<std::string>();
  int checked = 0;
  for (int s = 0; s < int(ids.size()); ++s) {
    auto d = dijkstra(int(ids.size()), edges, s);
    for (int t = 0; t < int(ids.size()); ++t) {
      const float got = g.distance(ids[s], ids[t]);
      if (std::isinf(d[t])) {
        EXPECT_EQ(got, kUnreachable);
      } else {
        EXPECT_NEAR(got, d[t], 1e-4);
      }
      ++checked;
      // The reconstructed path has the same length.
      if (s % 7 == 0 && !std::isinf(d[t])) {
        EXPECT_NEAR(g.pathLength(g.shortestPath(g.index(ids[s]), g.index(ids[t]))), d[t], 1e-4);
      }
    }
  }
  EXPECT_GT(checked, 1000);
}
