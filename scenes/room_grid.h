// A room's walkable floor as a 5 cm occupancy grid: the cells where a disc of some radius
// fits between the room's walls and the obstacle footprints, and a 4-neighbour flood fill
// over them. Placement keeps every door of a room connected with it, view selection picks a
// reachable camera spot with it, and the tests measure reachability the same way.
#pragma once

#include "scenes/floor_plan.h"

#include <cstdint>
#include <vector>

namespace emnav::scenes {

// Grid step; cell centres lie at world multiples of it, so every grid over a house agrees.
constexpr float kGridCell = 0.05f;
// Depth of the zone in front of a door (on both sides) that placement keeps clear.
constexpr float kDoorClearDepth = 1.0f;

// The free cells of a room's interior for a disc of a given radius.
struct RoomGrid {
  float x0 = 0, y0 = 0;  // world position of cell (0, 0)'s centre
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> free;
  bool at(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny && free[std::size_t(j) * nx + i]; }
  Vec2 center(int i, int j) const { return {x0 + kGridCell * i, y0 + kGridCell * j}; }
  bool cellOf(const Vec2& p, int& i, int& j) const;
};
RoomGrid roomGrid(const Rect& interior, const std::vector<Rect>& obstacles, float radius);
// Cells reachable (4-neighbour) from the cell nearest `seed`; empty when that cell is blocked.
std::vector<std::uint8_t> floodFrom(const RoomGrid& g, const Vec2& seed);

// A point 0.55 m in front of a door on the room's side (for connectivity checks).
Vec2 doorSeed(const FloorPlan& plan, const Door& d, int room);

}  // namespace emnav::scenes
