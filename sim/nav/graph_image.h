// Top-down image of a nav graph over the scene's floor plan: one panel per floor, the plan
// as a horizontal section of the mesh at 1 m (walls, tall furniture: dark) and 0.5 m (low
// furniture: light), rooms tinted and labelled, edges grey, nodes coloured by room (or by
// component, for `emnav audit --plans`).
#pragma once

#include "assets/scene.h"
#include "render/image.h"
#include "sim/nav/nav_graph.h"

#include <string>
#include <vector>

namespace emnav::sim {

struct GraphImageOptions {
  float pixels_per_metre = 40.0f;
  bool labels = true;                     // room names
  bool by_component = false;              // nodes coloured by component, those off the largest ringed red
  std::vector<std::string> marked_rooms;  // outlined red and labelled "(uncovered)"
  std::vector<float> storeys;             // floor heights drawn as panels even where no node stands
};

render::ImageRGB drawGraph(const assets::Scene& scene, const NavGraph& g, const GraphImageOptions& opt = {});

}  // namespace emnav::sim
