// Triangulates planar polygons with holes and overlaps (GLU's tessellator, Debian's
// libglu1-mesa; no GL context needed): room floors minus stair openings, wall faces.
#pragma once

#include "assets/scene.h"

#include <array>
#include <vector>

namespace emnav::assets {

using Contour = std::vector<Vec2>;

// The triangles covering the points of the plane inside `keep` (union of its contours, any
// orientation) and outside every contour of `cut`; each triangle counter-clockwise.
std::vector<std::array<Vec2, 3>> tessellateDifference(const std::vector<Contour>& keep,
                                                      const std::vector<Contour>& cut);

// Signed area (positive counter-clockwise), in double for long thin outlines.
double signedArea(const Contour& c);

}  // namespace emnav::assets
