// Splitting large triangles into a grid of small ones, so that per-vertex data (baked light)
// can vary across a wall or a floor.
#pragma once

#include "assets/scene.h"

#include <vector>

namespace emnav::assets {

// Replaces each triangle t with selected[t] whose longest edge exceeds `max_edge` by n x n
// triangles (n = ceil(longest / max_edge)), with its material, object and region; vertex
// attributes (positions, normals, uvs, light) are interpolated. A vertex on an edge is computed
// from that edge's end points in one fixed order, so two triangles that share an edge and split
// it alike (a quad's two halves) get bit-identical vertices along it: no cracks.
// Other triangles and their vertices are kept as they are; objects' bounds do not change.
void subdivideTriangles(Scene& scene, float max_edge, const std::vector<bool>& selected);

}  // namespace emnav::assets
