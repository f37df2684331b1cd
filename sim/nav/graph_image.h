// Top-down image of a nav graph over the scene's floor plan: one panel per floor, the plan
// as a horizontal section of the mesh at 1 m (walls, tall furniture: dark) and 0.5 m (low
// furniture: light), rooms tinted and labelled, edges grey, nodes coloured by room.
#pragma once

#include "assets/scene.h"
#include "render/image.h"
#include "sim/nav/nav_graph.h"

namespace emnav::sim {

struct GraphImageOptions {
  float pixels_per_metre = 40.0f;
  bool labels = true;  // room names
};

render::ImageRGB drawGraph(const assets::Scene& scene, const NavGraph& g, const GraphImageOptions& opt = {});

}  // namespace emnav::sim
