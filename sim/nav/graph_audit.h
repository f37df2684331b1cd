// Checks a nav graph against its scene, independently of how the builder made it:
//   coverage   the share of indoor room floor (outdoor room types excluded) within `reach`
//              of a node on the same floor, on a 10 cm raster of the room polygons: of all of
//              it, and of its free part (no furniture over it below 1.8 m: the floor a
//              person can stand on);
//   walls      every edge as segments 0.3, 1.0 and 1.5 m above the floor, intersected with the
//              triangles of the scene's "wall" objects (door and window openings have no wall
//              triangles, so they are excepted by construction). The floor: under the edge's
//              ends for a level edge; for a sloped one (a stair) the upward-facing surfaces
//              under it, walked every 10 cm from one end (a chord of a curved stair runs up to
//              half a metre off the treads under it), else the line between the ends;
//   components each with its nodes, the levels and rooms it reaches, and for every one but
//              the largest a reason it is an island.
#pragma once

#include "assets/scene.h"
#include "sim/nav/nav_graph.h"

#include <string>
#include <vector>

namespace emnav::sim {

struct GraphComponentInfo {
  int nodes = 0;
  std::vector<int> levels;  // NavNode::floor values, sorted
  std::vector<int> rooms;   // region indices, sorted
  std::string reason;       // why it is apart from the largest ("" for the largest)
};

struct WallCrossing {
  int a = 0, b = 0;      // node indices
  float height = 0;      // above the floor, metres
  std::string category;  // of the geometry crossed
};

struct GraphAudit {
  double indoor_area = 0, covered_area = 0;  // m²
  double free_area = 0, free_covered_area = 0;
  double coverage() const { return indoor_area > 0 ? covered_area / indoor_area : 0.0; }
  double freeCoverage() const { return free_area > 0 ? free_covered_area / free_area : 0.0; }
  std::vector<std::string> uncovered_rooms;  // under half covered
  std::size_t wall_triangles = 0, edges_checked = 0;
  std::vector<WallCrossing> crossings;
  // Edges through any other geometry between 0.3 and 1.5 m above the floor (furniture, stairs'
  // sides, railings, a mesh's unnamed walls): everything but walls (counted above) and the
  // categories the agent walks through (doors).
  std::vector<WallCrossing> other_crossings;
  std::vector<GraphComponentInfo> components;  // largest first
};

GraphAudit auditGraph(const assets::Scene& scene, const NavGraph& graph, float reach = 1.0f);

}  // namespace emnav::sim
