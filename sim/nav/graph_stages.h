// The stages of nav-graph extraction (graph_builder.h lists them and their rules), each a
// function of what it reads, so that each rule can be tested on a scene built for it.
// buildNavGraph runs them in order; a stage throws emnav::Error naming the scene when what it
// found leaves nothing for the next.
#pragma once

#include "assets/scene.h"
#include "sim/nav/nav_graph.h"
#include "sim/nav/physics_world.h"

#include <cstddef>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace emnav::sim {

// 1. Standing spots.
struct SpotCandidate {
  Vec3 p;
  bool ceiling = false;   // a surface above it
  bool building = false;  // a ceiling, or in an indoor room region, or enclosed by the building
};
struct StandingSpots {
  std::vector<SpotCandidate> candidates;  // where the agent stands and fits, in scan order
  std::vector<Vec3> spots;                // the candidates indoors by the rule
  std::string indoor;                     // the rule applied ("ceiling", "building" or "any")
  std::string warning;                    // why "auto" chose "building" (empty: it did not)
  // What the columns found, for the errors' figures.
  std::size_t columns = 0, upward = 0, low_headroom = 0, no_fit = 0, with_ceiling = 0, in_building = 0;
  std::size_t not_floor = 0;  // upward surfaces of furniture and roofs, not counted in `upward`
  std::size_t passage = 0;    // candidates moved into a narrow passage from a spot that did not fit
};
// The indoor rules (GraphBuilderConfig::indoor): "auto", "ceiling", "building", "any".
const std::vector<std::string>& indoorRules();
// Casts a jittered grid of vertical columns (cell `sample_spacing`, jitter drawn from rng, two
// draws per column) over `box`: every upward walkable surface (slope <= max_slope) not of
// furniture or a roof with the agent's headroom where it fits, or on a stair where a person stands; then the indoor
// rule (GraphBuilderConfig::indoor). Throws emnav::Error naming the scene when no spot is indoors, with the figures and
// what to try.
StandingSpots findStandingSpots(const assets::Scene& scene, const PhysicsWorld& world, const assets::Aabb& box,
                                float sample_spacing, const std::string& indoor, std::mt19937& rng,
                                bool passages = false);
// The candidates indoors by the "building" rule (the hint of a failed "ceiling" build).
std::size_t countBuildingSpots(const assets::Scene& scene, const PhysicsWorld& world,
                               const std::vector<SpotCandidate>& candidates);

// 2. Levels: clusters of spot heights (gaps under 5 cm) with at least min_level_area of floor
// (a spot stands for cell_area) and a quarter of the largest cluster's, so that beds and tables
// of one height across rooms do not add up to a floor; only heights shared by 0.5 m² of spots
// within 1 cm count (a ramp's spread-out spots do not bridge two floors). Floor heights (the
// clusters' medians), ascending.
std::vector<float> findLevels(const std::vector<Vec3>& spots, float cell_area, float min_level_area);
// The highest level at most max_step below z (0 when none is).
int levelOf(const std::vector<float>& levels, float z, float max_step);
// Whether z is within max_step of a level.
bool onLevel(const std::vector<float>& levels, float z, float max_step);

// The floor the points stand for: distinct grid columns of `cell_area` (and 10 cm heights), so
// that the extra spots on a passage's centre line count no more floor than the grid's.
double floorAreaOf(const std::vector<Vec3>& points, float cell_area);

// 3. Roadmap: OMPL PRM over the spots.
struct Roadmap {
  std::vector<Vec3> p;
  std::vector<std::vector<Neighbor>> adj;
  std::vector<int> comp;   // component per vertex (keepFloorComponents)
  std::vector<bool> kept;  // in a component that stays
  std::size_t edges = 0;   // undirected
};
// The valid-state sampler hands out the spots shuffled by rng (the roadmap is deterministic);
// a state is valid with a floor under it where the agent fits; a motion, when the agent walks
// it straight (PhysicsWorld::canMoveStraight) and it is at most max(3 cells, 2.5 steps) long.
Roadmap buildRoadmap(const std::vector<Vec3>& spots, const PhysicsWorld& world, const assets::Aabb& box,
                     float sample_spacing, unsigned neighbors, std::mt19937& rng);
// Keeps the components of at least min_island_area whose vertices stand mostly on a level
// (table tops and beds are not); returns how many vertices it dropped.
std::size_t keepFloorComponents(Roadmap& rm, const std::vector<float>& levels, float cell_area, float min_island_area,
                                float max_step);

// 4. Nodes.
struct NodeRules {
  float spacing = 2.25f, cover_ratio = 0.7f;
  bool door_nodes = true;
};
struct NodeSelection {
  std::vector<int> nodes;  // roadmap vertex per node
  std::vector<int> room;   // region index per roadmap vertex (-1: none or not kept)
  int door_nodes = 0, room_seed_nodes = 0;
};
// A node in each doorway (where kept roadmap edges cross between rooms: their midpoints
// clustered per room pair, the vertex nearest each cluster's centre, unless a node is within
// half the spacing), then one in every room without one (the vertex nearest its centroid),
// then farthest-point selection in roadmap distance until every kept vertex is within
// cover_ratio * spacing of a node.
NodeSelection placeNodes(const Roadmap& rm, const assets::Scene& scene, const NodeRules& rules);

// 5. Edges between nodes (indices into `nodes`, a < b).
using NodeEdges = std::set<std::pair<int, int>>;
// Node pairs within max_edge the agent walks straight between, both ways.
NodeEdges straightEdges(const Roadmap& rm, const std::vector<int>& nodes, const PhysicsWorld& world, float max_edge);
// Joins node components that the roadmap connects: along the roadmap's shortest path between
// them, nodes where a straight move no longer reaches (appended to `nodes`), each connected to
// its neighbours as straightEdges would. Returns how many nodes it added.
int joinComponents(const Roadmap& rm, std::vector<int>& nodes, NodeEdges& edges, const PhysicsWorld& world,
                   float max_edge);
// Drops near-collinear shortcuts, longest first: u-v when some w has edges u-w and w-v at an
// angle of collinear_deg or straighter (180 keeps every edge). Connectivity never changes.
void pruneCollinear(const Roadmap& rm, const std::vector<int>& nodes, NodeEdges& edges, float collinear_deg);

// The graph: a node per selected vertex, at camera height, with Matterport-looking ids.
NavGraph assembleGraph(const std::string& scan, const Roadmap& rm, const NodeSelection& sel, const NodeEdges& edges,
                       const std::vector<float>& levels, const AgentBody& body);
// FNV-1a over the scan, the position in mm and the index: stable ids.
std::string nodeId(const std::string& scan, const Vec3& p, int index);

}  // namespace emnav::sim
