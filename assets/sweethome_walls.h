// Sweet Home 3D walls as solid geometry in emnav's frame: straight, sloping (heightAtEnd) and
// round (arcExtent, as straight pieces), with the openings of their doors and windows cut out.
#pragma once

#include "assets/scene_builder.h"
#include "assets/sweethome_home.h"

#include <array>
#include <vector>

namespace emnav::assets {

// Plan centimetres (y down the screen) -> emnav metres (z up): (x, y) -> (x, -y) / 100, a
// rotation of Sweet Home 3D's 3D frame (x, y up, z = plan y) like every y-up format's.
inline Vec2 fromPlan(const Vec2& p) { return Vec2(p.x() * 0.01f, -p.y() * 0.01f); }

// A piece's footprint in emnav's frame: its centre, rotated by the plan angle (clockwise on
// the plan's screen, so counter-clockwise negated here), counter-clockwise corners.
std::array<Vec2, 4> pieceFootprint(const SweetHomePiece& p);

// An opening through walls: the footprint of a door or window and the heights it spans.
struct WallOpening {
  std::array<Vec2, 4> footprint;
  float z0 = 0, z1 = 0;  // metres
};

// Emits one wall as prisms: its length split where openings begin and end, each part solid
// from the level's floor to the wall's top except where an opening crosses it. Walls joined
// to another at an end are lengthened by half their thickness there, so corners close.
void addSweetHomeWall(SceneBuilder& b, const SweetHomeWall& w, float base_z, float height_start, float height_end,
                      const std::vector<WallOpening>& openings, int material, int object);

}  // namespace emnav::assets
