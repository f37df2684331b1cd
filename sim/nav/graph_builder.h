// Nav-graph extraction from any mesh (OMPL roadmap + Bullet collision), Matterport-like.
//
// 1. Standing spots: a jittered grid of vertical columns over the scene; in each column,
//    every upward walkable surface (slope <= max_slope) under a ceiling with the agent's
//    headroom where the capsule fits, or on a stair where a person stands (the stair rule in
//    physics_world.h: a foot on the tread, the upper body clear), all storeys at once; not
//    on furniture (a bed's or a table's top: people stand beside them; rugs are floor) or a
//    roof.
// 2. Levels: clusters of spot heights with at least `min_level_area` of floor and a quarter
//    of the largest cluster's.
// 3. Roadmap: OMPL PRM over R^3 whose valid-state sampler hands out the spots (shuffled with
//    the seed, so the roadmap is deterministic), state validity = floor + fits, motion
//    validity = PhysicsWorld::canMoveStraight (floor-following, a riser per short step, so
//    stairs connect levels).
//    Components that are small or not on a level (table tops, beds) are dropped.
// 4. Nodes: doorway nodes (where roadmap edges cross between rooms), one node per room
//    without one, then farthest-point selection in roadmap-geodesic distance until every
//    spot is within cover_ratio * spacing of a node.
// 5. Edges: node pairs within `max_edge` the agent can walk straight between (both ways),
//    minus near-collinear shortcuts over a node in between (collinear_deg; 180 keeps them);
//    components that the roadmap connects are joined by inserting nodes along the
//    roadmap's path.
// Rooms come from the scene's regions (Scene::regionAt); rooms without a node and
// disconnected islands are logged (spdlog::warn) and listed in the report.
#pragma once

#include "assets/scene.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/graph_stages.h"
#include "sim/nav/nav_graph.h"
#include "sim/nav/physics_world.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace emnav::sim {

struct GraphBuilderConfig {
  AgentBody body;
  std::string scan;       // graph name; default: the scene file's stem
  float spacing = 2.25f;  // target distance between neighbouring nodes (m)
  // Farthest-point selection stops when every sample is within cover_ratio * spacing of a
  // node. Measured (`emnav graph`, 24 houses of `gen-houses --count 24 --seed 1`, and the
  // FZK-Haus): 0.7 with pruning at 170 degrees gives degree 2.74 / mean edge 1.64 m on the
  // houses and 3.42 / 2.21 m on the FZK-Haus; 0.5 without pruning 3.56 / 1.85 m on the
  // houses but 5.90 / 2.15 m on the FZK-Haus (Matterport: 4.1, 2.27 m). Generated rooms
  // are small and joined by doors, so their degree stays low at Matterport's density.
  float cover_ratio = 0.7f;
  float max_edge = 3.5f;  // longest edge (m)
  // Grid cell of the roadmap's samples (m). 0.2: a 0.3 grid missed passages 0.6 m wide
  // (0.1 m wider than the agent) in 2 of 24 generated houses, leaving rooms as islands.
  float sample_spacing = 0.2f;
  unsigned neighbors = 12;  // PRM: k nearest neighbours tried per sample
  unsigned seed = 1;
  float min_level_area = 4.0f;   // m^2 of floor for a height to count as a level
  float min_island_area = 1.0f;  // m^2: smaller roadmap components are dropped
  bool door_nodes = true;        // a node in each doorway between rooms
  // Spots moved onto narrow passages' centre lines (graph_stages.h): imported homes' doors
  // leave a 0.46 m body 2 cm (house_graph_settings.h); generated houses' 0.9 m doors need none.
  bool passage_spots = false;
  float collinear_deg = 170.0f;  // drop edge u-v when some w has u-w-v edges and angle >= this (180: keep)
  // Which spots are indoors (the graph covers the inside of the building only):
  //   "ceiling"  a surface above the spot (a ceiling, a roof or the storey above);
  //   "building" a ceiling, or inside a room region that is not outdoor, or enclosed by the
  //              building: 12 of 16 level rays 1 m above the floor hit something within 50 m
  //              (meshes exported without ceilings, e.g. Sweet Home 3D's);
  //   "rooms"    a ceiling, or inside a room region, outdoor ones too (generated houses'
  //              terraces and balconies);
  //   "any"      every spot (a courtyard, a mesh that is all outdoors);
  //   "auto"     "ceiling" when at least half of the "building" spots have a ceiling above
  //              them, else "building" (the report says which it chose).
  std::string indoor = "auto";
  std::vector<std::string> passable = {"door"};  // categories the agent walks through
  // Furniture (assets/furniture_categories.h, rugs aside) collides as each object's bounding
  // box: generated houses furnished with catalog models, whose thousands of small triangles
  // made graph building 14x slower (Bullet's contact test near dense triangles), and whose
  // boxes are what placement kept clear around them.
  bool furniture_boxes = false;
  nlohmann::json toJson() const;
};

// GraphBuilderConfig's fields, once (assets/core/config_fields.h): the JSON key (the graph
// sidecar's params, house.json's graph_settings), the `emnav graph` flag where it has one, and
// the values each admits; the Python bindings take the same keys.
template <class V>
void visitFields(V& v, GraphBuilderConfig& c) {
  v("scan", c.scan);
  v("spacing", c.spacing, Flag("--spacing", "target distance between neighbouring nodes (m)").range(0.5, 10.0));
  v("cover_ratio", c.cover_ratio,
    Flag("--cover-ratio", "nodes are added until every walkable spot is within cover-ratio * spacing of one")
        .range(0.2, 2.0));
  v("max_edge", c.max_edge, Flag("--max-edge", "longest edge (m), at least --spacing").positive());
  v("sample_spacing", c.sample_spacing,
    Flag("--sample-spacing", "grid cell of the roadmap samples (m)").above(0.0).atMost(1.0));
  v("neighbors", c.neighbors, Flag::jsonOnly().positive());
  v("seed", c.seed, Flag("--seed", "random seed (same seed, same graph)"));
  v("min_level_area", c.min_level_area, Flag::jsonOnly().nonNegative());
  v("min_island_area", c.min_island_area, Flag::jsonOnly().nonNegative());
  v("door_nodes", c.door_nodes);
  v("passage_spots", c.passage_spots);
  v("collinear_deg", c.collinear_deg,
    Flag("--collinear-deg", "drop edge u-v when u-w-v is an edge pair at this angle or straighter (180: keep all)")
        .range(90.0, 180.0));
  v("indoor", c.indoor,
    Flag("--indoor",
         "which spots are indoors: ceiling (a surface above), building (a ceiling, a room region or enclosed by "
         "walls: meshes without ceilings), rooms (a ceiling or any room region, terraces too), any, or auto (ceiling "
         "unless most indoor spots have none)")
        .choices(indoorRules()));
  v("passable", c.passable);
  v("furniture_boxes", c.furniture_boxes);
  v.object("agent", c.body);
}
// Missing keys keep their values; unknown keys and bad values throw emnav::Error naming `where`.
inline void fromJson(const nlohmann::json& j, const std::string& where, GraphBuilderConfig& c) {
  readFields(j, where, c);
}

struct GraphBuildReport {
  std::size_t spots = 0, roadmap_vertices = 0, roadmap_edges = 0, dropped_vertices = 0;
  std::size_t passage_spots = 0;   // of `spots`, moved into narrow passages (graph_stages.h)
  std::vector<float> levels;       // floor heights, ascending
  std::vector<double> level_area;  // walkable m^2 per level (kept roadmap)
  double walkable_area = 0.0;      // m^2 (kept roadmap)
  int nodes = 0, edges = 0, components = 0;
  int door_nodes = 0, room_seed_nodes = 0, repair_nodes = 0;
  std::vector<int> rooms_without_nodes;  // region indices
  std::string indoor;                    // the rule the spots were chosen by ("ceiling", "building", "any")
  std::vector<std::string> warnings;
  double seconds_spots = 0, seconds_roadmap = 0, seconds_nodes = 0, seconds_edges = 0, seconds_total = 0;
  std::size_t contact_tests = 0;
  nlohmann::json toJson() const;
};

// The extraction stages, in order; `on_stage` is called with each one's name when it is done.
inline constexpr const char* kGraphStages[] = {"spots", "roadmap", "nodes", "edges"};
inline constexpr int kGraphStageCount = 4;
using GraphStageCallback = std::function<void(const char* stage)>;

// Throws emnav::Error for an empty scene or a bad configuration.
NavGraph buildNavGraph(const assets::Scene& scene, const GraphBuilderConfig& cfg = {},
                       GraphBuildReport* report = nullptr, CollisionMeshPtr mesh = nullptr,
                       const GraphStageCallback& on_stage = {});

// The sidecar for a built graph: scene file, the configuration, the scene's rooms.
GraphSidecar makeSidecar(const assets::Scene& scene, const GraphBuilderConfig& cfg);

}  // namespace emnav::sim
