// How a home is laid out, measured the same way on generated and imported homes (the layout
// comparison of docs/results): its rooms with their areas and shapes, the rooms each one's doors
// (and stairs) lead to, open links (the graph walks from one room into another where no door of
// the file joins them: an open plan, an arch), and its storeys. `emnav audit --json` writes it.
#pragma once

#include "assets/scene.h"
#include "sim/nav/nav_graph.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::sim {

struct LayoutRoom {
  std::string label;
  int level = 0;
  double area = 0;           // m²
  bool rectangular = false;  // four corners of 90° (within 5°)
  int doors = 0;             // rooms its doors and stairs lead to
  bool open_plan = false;    // an open link to another room that is no hallway, landing or stairs
};

struct LayoutStats {
  int storeys = 0;                // levels with a room of 4 m² or more
  std::vector<LayoutRoom> rooms;  // indoor rooms of 1 m² or more; stairs and outdoor rooms apart
  int stairs_rooms = 0, outdoor_rooms = 0;
  double indoor_area = 0, open_plan_area = 0;  // m²
};

LayoutStats layoutStats(const assets::Scene& scene, const NavGraph& graph);
nlohmann::json toJson(const LayoutStats& s);

}  // namespace emnav::sim
