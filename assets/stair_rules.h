// Stairs as building codes make them, once for the generator (scenes/floor_plan.cpp builds its
// stairs inside these ranges) and for reading real homes (sim/nav/stair_detection.h finds runs
// of treads in meshes that name nothing). Rise: the height of one step; going: the depth of a
// tread on the walking line (codes: rise 0.15-0.19 m, going 0.26-0.30 m in homes; the ranges
// below also take steep attic stairs and shallow outdoor ones).
#pragma once

namespace emnav::assets {

inline constexpr float kStairRiseMin = 0.13f, kStairRiseMax = 0.22f;
inline constexpr float kStairGoingMin = 0.22f, kStairGoingMax = 0.35f;
// A stair joins two storeys: its treads run from one floor to another at least this far above.
inline constexpr float kStairMinClimb = 1.5f;
// Exporters draw some stairs schematically, with fewer and higher steps than were built
// (Allplan's IFC2x stairs: every other riser, 0.35 m). A stair the file names whose drawn
// risers lie above kStairRiseMax, up to this, is climbed at its drawn riser: the building
// has a stair there. Higher steps than this are no stair a person climbs, however named.
inline constexpr float kStairDrawnRiseMax = 2.0f * kStairRiseMax;

}  // namespace emnav::assets
