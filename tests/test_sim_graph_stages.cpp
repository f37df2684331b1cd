// The nav-graph builder's five stages (sim/nav/graph_stages.h), each on a scene built for its
// rule: standing spots need headroom and room for the capsule and, by the ceiling rule, a
// ceiling; levels are floors of enough area; the roadmap keeps floor components and drops
// table tops; nodes go in doorways and cover every walkable spot; edges never pass a wall,
// join what the roadmap joins and drop near-collinear shortcuts.
#include "sim/nav/graph_stages.h"

#include "assets/core/error.h"
#include "assets/scene_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <set>

using namespace emnav;
using namespace emnav::sim;
using assets::Vec3;

namespace {

// Scenes of slabs and walls (solid boxes), metres, z up; a storey is 2.5 m floor to ceiling.
struct Builder {
  assets::SceneBuilder b;
  int m = b.addMaterial("grey", Vec3(0.7f, 0.7f, 0.7f));
  int obj = b.addObject("shell_0", "wall");
  void solid(float x0, float y0, float z0, float x1, float y1, float z1) {
    b.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), m, obj);
  }
  // Floor and ceiling slabs over [x0, x1] x [y0, y1].
  void storey(float x0, float y0, float x1, float y1, bool ceiling = true) {
    solid(x0, y0, -0.2f, x1, y1, 0.0f);
    if (ceiling) solid(x0, y0, 2.5f, x1, y1, 2.7f);
  }
  // A wall from (x0, y0) to (x1, y1), 0.1 m thick, floor to ceiling.
  void wall(float x0, float y0, float x1, float y1) {
    solid(std::min(x0, x1) - 0.05f, std::min(y0, y1) - 0.05f, 0.0f, std::max(x0, x1) + 0.05f, std::max(y0, y1) + 0.05f,
          2.5f);
  }
  void room(const std::string& name, float x0, float y0, float x1, float y1) {
    assets::Region r;
    r.name = name;
    r.label = "bedroom";
    r.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    b.addRegion(r);
  }
  assets::Scene build() { return b.build(); }
};

struct World {
  explicit World(const assets::Scene& s)
      : scene(s), mesh(std::make_shared<const CollisionMesh>(scene)), physics(mesh, AgentBody{}) {}
  assets::Scene scene;
  CollisionMeshPtr mesh;
  PhysicsWorld physics;
};

StandingSpots spotsOf(World& w, const std::string& indoor = "auto", unsigned seed = 1) {
  std::mt19937 rng(seed);
  return findStandingSpots(w.scene, w.physics, w.mesh->bounds(), 0.2f, indoor, rng);
}

// The roadmap of a scene's spots, with its floor components kept.
Roadmap roadmapOf(World& w, std::vector<float>* levels_out = nullptr) {
  std::mt19937 rng(1);
  const StandingSpots s = findStandingSpots(w.scene, w.physics, w.mesh->bounds(), 0.2f, "ceiling", rng);
  const std::vector<float> levels = findLevels(s.spots, 0.04f, 4.0f);
  Roadmap rm = buildRoadmap(s.spots, w.physics, w.mesh->bounds(), 0.2f, 12, rng);
  keepFloorComponents(rm, levels, 0.04f, 1.0f, w.physics.body().max_step);
  if (levels_out) *levels_out = levels;
  return rm;
}

// The kept roadmap vertex nearest (x, y) on the floor.
int vertexNear(const Roadmap& rm, float x, float y) {
  int best = -1;
  float bd = 1e9f;
  for (int v = 0; v < int(rm.p.size()); ++v) {
    const float d = std::hypot(rm.p[std::size_t(v)].x() - x, rm.p[std::size_t(v)].y() - y);
    if (rm.kept[std::size_t(v)] && d < bd) bd = d, best = v;
  }
  return best;
}

// Roadmap distances from every node over kept vertices (an independent multi-source Dijkstra).
std::vector<float> distanceToNodes(const Roadmap& rm, const std::vector<int>& nodes) {
  std::vector<float> d(rm.p.size(), 1e9f);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int v : nodes) d[std::size_t(v)] = 0, pq.push({0.0f, v});
  while (!pq.empty()) {
    auto [du, u] = pq.top();
    pq.pop();
    if (du > d[std::size_t(u)]) continue;
    for (const auto& nb : rm.adj[std::size_t(u)])
      if (rm.kept[std::size_t(nb.node)] && du + nb.length < d[std::size_t(nb.node)]) {
        d[std::size_t(nb.node)] = du + nb.length;
        pq.push({d[std::size_t(nb.node)], nb.node});
      }
  }
  return d;
}

}  // namespace

// Stage 1. A 4 x 4 m room with a pillar and a shelf board at 1.2 m over one side, and an open
// terrace beside it without a ceiling.
TEST(GraphStages, SpotsNeedHeadroomRoomForTheCapsuleAndByTheCeilingRuleACeiling) {
  Builder h;
  h.storey(0, 0, 4, 4);
  h.storey(4, 0, 8, 4, /*ceiling=*/false);
  h.solid(1.85f, 1.85f, 0.0f, 2.15f, 2.15f, 2.5f);  // pillar, 0.3 m square
  h.solid(3.0f, 0.0f, 1.15f, 4.0f, 4.0f, 1.2f);     // shelf board: 1.15 m of headroom under it
  World w(h.build());
  const float radius = w.physics.body().radius;

  const StandingSpots room = spotsOf(w, "ceiling");
  EXPECT_EQ(room.indoor, "ceiling");
  ASSERT_GT(room.spots.size(), 100u);
  for (const Vec3& p : room.spots) {
    EXPECT_NEAR(p.z(), 0.0f, 1e-3) << p.transpose();
    EXPECT_LT(p.x(), 3.0f) << "under the shelf board or on the terrace: " << p.transpose();
    const float dx = std::max(std::abs(p.x() - 2.0f) - 0.15f, 0.0f),
                dy = std::max(std::abs(p.y() - 2.0f) - 0.15f, 0.0f);
    EXPECT_GE(std::hypot(dx, dy), radius - 0.01f) << "the capsule touches the pillar at " << p.transpose();
  }
  EXPECT_GT(room.low_headroom, 0u);
  EXPECT_GT(room.no_fit, 0u);
  EXPECT_EQ(room.passage, 0u) << "a pillar's edge is no passage";
  // Every spot of the room's free floor: about (3 x 4 m - the pillar's ring) / 0.04 m² per column.
  EXPECT_GT(double(room.spots.size()), 0.8 * (3.0 * 4.0 - 0.8) / 0.04);

  const StandingSpots any = spotsOf(w, "any");
  const auto terrace = std::count_if(any.spots.begin(), any.spots.end(), [](const Vec3& p) { return p.x() > 4.2f; });
  EXPECT_GT(terrace, 300) << "the terrace is walkable by the 'any' rule";
  EXPECT_EQ(any.spots.size(), any.candidates.size());

  // The same seed gives the same spots; another seed jitters them elsewhere.
  EXPECT_EQ(spotsOf(w, "ceiling", 1).spots, room.spots);
  EXPECT_NE(spotsOf(w, "ceiling", 2).spots, room.spots);
  EXPECT_THROW(spotsOf(w, "roof"), Error);
}

// Stage 1: people stand beside a bed, not on it (its top is floor-like: level, 3 m², with
// headroom), nor on a roof; a rug is floor.
TEST(GraphStages, SpotsAreNotOnFurnitureOrRoofsButOnRugs) {
  Builder h;
  h.storey(0, 0, 6, 4);
  h.b.box(Vec3(0.2f, 0.2f, 0), Vec3(2.2f, 1.8f, 0.5f), h.m, h.b.addObject("bed_0", "bed"));
  h.b.box(Vec3(3.0f, 2.0f, 0), Vec3(5.0f, 3.8f, 0.01f), h.m, h.b.addObject("rug_0", "rug"));
  h.b.box(Vec3(3.0f, 0.2f, 0), Vec3(4.5f, 1.5f, 0.3f), h.m, h.b.addObject("box_0", "furniture"));
  h.b.box(Vec3(0.2f, 2.2f, 0.6f), Vec3(2.2f, 3.8f, 0.7f), h.m, h.b.addObject("roof_0", "roof"));  // a low roof slab
  World w(h.build());
  const StandingSpots s = spotsOf(w, "ceiling");
  EXPECT_GT(s.not_floor, 100u);  // the bed's, the box's and the roof's tops: ~(3.2 + 2 + 3.2) m² / 0.04
  std::size_t on_rug = 0;
  for (const Vec3& p : s.spots) {
    EXPECT_LT(p.z(), 0.05f) << "on a piece of furniture or a roof: " << p.transpose();
    on_rug += p.z() > 0.005f;
  }
  EXPECT_GT(on_rug, 30u) << "the rug is floor";
}

// Stages 1 and 3: a gap 3 cm wider than the 0.50 m body, which a 0.2 m grid would put a spot in
// by chance only (3 cm of 20), gets spots moved into it from beside it, and the roadmap joins
// the two sides through it on every seed.
TEST(GraphStages, SpotsAreMovedIntoANarrowPassageAndTheRoadmapPassesIt) {
  Builder h;
  h.storey(0, 0, 6, 4);
  h.solid(2.95f, 0.0f, 0.0f, 3.05f, 1.735f, 2.5f);
  h.solid(2.95f, 2.265f, 0.0f, 3.05f, 4.0f, 2.5f);
  World w(h.build());
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    const StandingSpots s = findStandingSpots(w.scene, w.physics, w.mesh->bounds(), 0.2f, "ceiling", rng, true);
    EXPECT_GT(s.passage, 0u) << "seed " << seed;
    for (const Vec3& p : s.spots) EXPECT_TRUE(w.physics.fits(p)) << p.transpose();
    Roadmap rm = buildRoadmap(s.spots, w.physics, w.mesh->bounds(), 0.2f, 12, rng);
    keepFloorComponents(rm, findLevels(s.spots, 0.04f, 4.0f), 0.04f, 1.0f, w.physics.body().max_step);
    const int a = vertexNear(rm, 1.0f, 2.0f), b = vertexNear(rm, 5.0f, 2.0f);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    EXPECT_EQ(rm.comp[std::size_t(a)], rm.comp[std::size_t(b)]) << "seed " << seed << ": the gap is not passed";
  }
}

TEST(GraphStages, ASceneWithNoIndoorSpotIsAnErrorThatSaysWhatToTry) {
  Builder h;
  h.storey(0, 0, 4, 4, /*ceiling=*/false);
  World w(h.build());
  try {
    spotsOf(w, "ceiling");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("try --indoor building"), std::string::npos) << e.what();
  }
}

// Stage 2: clusters of spot heights.
TEST(GraphStages, LevelsAreFloorsOfEnoughAreaNotFurnitureTopsOfOneHeight) {
  std::vector<Vec3> spots;
  auto add = [&](int n, float z, float dz = 0.0f) {
    for (int i = 0; i < n; ++i) spots.emplace_back(float(i) * 0.2f, 0.0f, z + dz * float(i % 5));
  };
  add(1000, 0.0f, 0.009f);  // 40 m² of ground floor, 4 cm of unevenness: one level
  add(400, 2.9f);           // 16 m² upstairs
  add(150, 0.75f);          // 6 m² of table and bed tops: area enough, but under a quarter of the largest
  add(50, 1.6f);            // 2 m² of a landing: too small
  const std::vector<float> levels = findLevels(spots, 0.04f, 4.0f);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_NEAR(levels[0], 0.018f, 0.02f);
  EXPECT_NEAR(levels[1], 2.9f, 1e-4);
  EXPECT_EQ(levelOf(levels, 0.1f, 0.25f), 0);
  EXPECT_EQ(levelOf(levels, 2.7f, 0.25f), 1);  // a step below the upper floor belongs to it
  EXPECT_EQ(levelOf(levels, 1.6f, 0.25f), 0);
  EXPECT_TRUE(onLevel(levels, 3.1f, 0.25f));
  EXPECT_FALSE(onLevel(levels, 0.75f, 0.25f));
  EXPECT_TRUE(findLevels({}, 0.04f, 4.0f).empty());
}

// Stage 3: a room with a 1.5 x 1.5 m platform 0.75 m high (a bed: 2.25 m², no level) and a
// doorless closet (an island on the floor level).
TEST(GraphStages, TheRoadmapKeepsFloorComponentsAndDropsFurnitureTops) {
  Builder h;
  h.storey(0, 0, 6, 4);
  h.solid(0.5f, 0.5f, 0.0f, 2.0f, 2.0f, 0.75f);  // platform
  h.wall(4, 0, 4, 4);                            // the closet [4, 6] x [0, 4], no door
  World w(h.build());
  std::vector<float> levels;
  const Roadmap rm = roadmapOf(w, &levels);
  ASSERT_EQ(levels.size(), 1u);
  EXPECT_NEAR(levels[0], 0.0f, 1e-3);
  std::size_t on_platform = 0, kept_on_platform = 0;
  std::set<int> room_comps, closet_comps;
  for (std::size_t v = 0; v < rm.p.size(); ++v) {
    const Vec3& p = rm.p[v];
    if (p.z() > 0.5f) {
      ++on_platform;
      kept_on_platform += rm.kept[v];
      continue;
    }
    if (!rm.kept[v]) continue;
    (p.x() < 4 ? room_comps : closet_comps).insert(rm.comp[v]);
  }
  EXPECT_GT(on_platform, 20u);
  EXPECT_EQ(kept_on_platform, 0u) << "a furniture top is not floor";
  ASSERT_EQ(room_comps.size(), 1u);
  ASSERT_EQ(closet_comps.size(), 1u);
  EXPECT_NE(*room_comps.begin(), *closet_comps.begin()) << "the closet's wall has no door";
  // Links are local moves the agent walks, never across the closet's wall.
  const float link = std::max(3.0f * 0.2f, 2.5f * w.physics.body().sample_step);
  for (std::size_t v = 0; v < rm.p.size(); ++v)
    for (const auto& nb : rm.adj[v]) {
      EXPECT_LE(nb.length, link + 1e-4f);
      EXPECT_EQ(rm.p[v].x() < 4, rm.p[std::size_t(nb.node)].x() < 4) << "a link through the wall";
    }
}

// Stage 4: two 4 x 4 m rooms joined by a 0.9 m doorway at (4, 2).
TEST(GraphStages, NodesStandInDoorwaysAndCoverEveryWalkableSpot) {
  Builder h;
  h.storey(0, 0, 8, 4);
  h.wall(4, 0, 4, 1.55f);
  h.wall(4, 2.45f, 4, 4);
  h.room("left", 0, 0, 4, 4);
  h.room("right", 4, 0, 8, 4);
  World w(h.build());
  const Roadmap rm = roadmapOf(w);
  const NodeRules rules{2.25f, 0.7f, true};
  const NodeSelection sel = placeNodes(rm, w.scene, rules);
  ASSERT_GE(sel.door_nodes, 1);
  // The first node placed is the doorway's.
  const Vec3& door = rm.p[std::size_t(sel.nodes.front())];
  EXPECT_NEAR(door.x(), 4.0f, 0.5f);
  EXPECT_NEAR(door.y(), 2.0f, 0.5f);
  std::set<int> rooms;
  for (int v : sel.nodes) rooms.insert(sel.room[std::size_t(v)]);
  EXPECT_EQ(rooms, (std::set<int>{0, 1}));
  const std::vector<float> d = distanceToNodes(rm, sel.nodes);
  for (std::size_t v = 0; v < rm.p.size(); ++v)
    if (rm.kept[v]) EXPECT_LT(d[v], rules.cover_ratio * rules.spacing + 1e-4f) << rm.p[v].transpose();
  // A denser cover takes more nodes; without doorway nodes none is counted as one.
  EXPECT_GT(placeNodes(rm, w.scene, {2.25f, 0.4f, true}).nodes.size(), sel.nodes.size());
  EXPECT_EQ(placeNodes(rm, w.scene, {2.25f, 0.7f, false}).door_nodes, 0);
}

// Stage 5: a U-shaped corridor 1.2 m wide (arms [0, 1.2] and [2.8, 4] x [0, 5], joined at
// y in [3.8, 5]); nodes at the two arms' ends only.
TEST(GraphStages, EdgesNeverPassAWallAndJoinWhatTheRoadmapJoins) {
  Builder h;
  h.storey(0, 0, 4, 5);
  h.solid(1.2f, 0.0f, 0.0f, 2.8f, 3.8f, 2.5f);  // the block between the arms
  World w(h.build());
  const Roadmap rm = roadmapOf(w);
  std::vector<int> nodes = {vertexNear(rm, 0.6f, 0.5f), vertexNear(rm, 3.4f, 0.5f), vertexNear(rm, 0.6f, 2.5f)};
  NodeEdges edges = straightEdges(rm, nodes, w.physics, 3.5f);
  EXPECT_EQ(edges, (NodeEdges{{0, 2}})) << "only the arm's own pair sees each other";
  const int added = joinComponents(rm, nodes, edges, w.physics, 3.5f);
  EXPECT_GT(added, 0);
  EXPECT_EQ(int(nodes.size()), 3 + added);
  // One component now, every edge walkable both ways and within max_edge.
  std::vector<std::pair<int, int>> list(edges.begin(), edges.end());
  std::vector<int> comp(nodes.size());
  std::iota(comp.begin(), comp.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return comp[std::size_t(x)] == x ? x : comp[std::size_t(x)] = find(comp[std::size_t(x)]);
  };
  for (auto [a, b] : list) {
    const Vec3 &pa = rm.p[std::size_t(nodes[std::size_t(a)])], &pb = rm.p[std::size_t(nodes[std::size_t(b)])];
    EXPECT_LE((pa - pb).norm(), 3.5f + 1e-4f);
    EXPECT_TRUE(w.physics.canMoveStraight(pa, pb) && w.physics.canMoveStraight(pb, pa));
    comp[std::size_t(find(a))] = find(b);
  }
  for (int k = 1; k < int(nodes.size()); ++k) EXPECT_EQ(find(k), find(0)) << "node " << k;
}

TEST(GraphStages, NearCollinearShortcutsAreDroppedLongestFirst) {
  // Nodes on a line, 1 m apart, and one off it: every pair of the line is an edge.
  Roadmap rm;
  rm.p = {Vec3(0, 0, 0), Vec3(1, 0.05f, 0), Vec3(2, 0, 0), Vec3(1, 1.5f, 0)};
  const std::vector<int> nodes = {0, 1, 2, 3};
  const NodeEdges all = {{0, 1}, {1, 2}, {0, 2}, {0, 3}, {2, 3}};
  NodeEdges edges = all;
  pruneCollinear(rm, nodes, edges, 170.0f);
  EXPECT_EQ(edges, (NodeEdges{{0, 1}, {1, 2}, {0, 3}, {2, 3}})) << "0-2 passes over node 1 (174 degrees)";
  edges = all;
  pruneCollinear(rm, nodes, edges, 175.0f);
  EXPECT_EQ(edges, all) << "174 degrees is not straight enough at 175";
  edges = all;
  pruneCollinear(rm, nodes, edges, 180.0f);
  EXPECT_EQ(edges, all);
}

TEST(GraphStages, TheGraphHasANodePerSelectionAtCameraHeightWithStableIds) {
  Roadmap rm;
  rm.p = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 3.0f)};
  NodeSelection sel;
  sel.nodes = {0, 1, 2};
  sel.room = {5, 6, -1};
  const AgentBody body;
  const NavGraph g = assembleGraph("scan", rm, sel, {{0, 1}}, {0.0f, 3.0f}, body);
  ASSERT_EQ(g.size(), 3);
  EXPECT_NEAR(g.node(1).position.z(), body.camera_height, 1e-6);
  EXPECT_EQ(g.node(0).room, 5);
  EXPECT_EQ(g.node(2).floor, 1);
  EXPECT_EQ(g.node(0).id, nodeId("scan", g.node(0).position, 0));
  EXPECT_EQ(g.node(0).id.size(), 32u);
  EXPECT_NE(nodeId("scan", g.node(0).position, 0), nodeId("other", g.node(0).position, 0));
  EXPECT_EQ(g.componentCount(), 2);
}
