// Furniture: >= 30 categories, each with a few procedural shape variants built from boxes and
// cylinders (a bed has legs, a frame, a mattress, a blanket, pillows and a headboard; a
// chair has legs, a seat and a back), and the placement rules by room type: against walls,
// nothing inside the clear zone in front of a door (1 m deep, both sides), no overlaps, and
// every door of a room still reachable by the agent (a capsule of radius 0.25 m; placement
// checks with 0.30 m on the same 5 cm grid the tests use, so it is conservative), and no
// pocket of floor the agent fits on but cannot reach (behind a bed, between a wardrobe and
// a corner).
#pragma once

#include "assets/scene_builder.h"
#include "scenes/floor_plan.h"
#include "scenes/house_style.h"
#include "scenes/rng.h"

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::scenes {

// Every category the generator can place (for tests and documentation).
const std::vector<std::string>& furnitureCategories();

// One placed piece. Local frame: x across the front (width w), y from back (-d/2, against the
// wall) to front (+d/2), z up from the base z0; `quarter` turns it counter-clockwise in
// quarter turns: 0 faces +y, 1 faces -x, 2 faces -y, 3 faces +x.
struct Item {
  std::string category;
  int variant = 0;
  int room = -1;
  Rect footprint;  // world plan rectangle
  float w = 0, d = 0, h = 0, z0 = 0;
  int quarter = 0;
  Paint main, second, accent;
  std::uint64_t seed = 0;  // draws of details (books, art, clothes)
  bool obstacle() const { return category != "rug"; }
  float top() const { return z0 + h; }
};

// Door zone depth and clearance radius used by placement.
constexpr float kDoorClearDepth = 1.0f;
constexpr float kPlacementRadius = 0.30f;
constexpr float kGridCell = 0.05f;
// Pockets: floor where the agent (radius kAgentRadius) stands but that the doors do not
// reach (more than two cells from the placement flood) may total at most kMaxPocketArea per
// room; a nav graph would make an unreachable island of a larger one.
constexpr float kAgentRadius = 0.25f;
constexpr float kMaxPocketArea = 0.5f;

// Places furniture in one room. Deterministic for the rng state.
std::vector<Item> furnishRoom(const FloorPlan& plan, int room, const HouseStyle& style, Rng& rng);

// Emits the item's triangles as object `object` and returns its dominant colour name (the
// paint covering the most surface).
std::string buildItem(const Item& item, assets::SceneBuilder& b, int object, MaterialCache& materials);

// The free cells (5 cm grid aligned to world multiples of kGridCell) of a room's interior
// for a disc of radius `radius` given the obstacle footprints: a helper shared by
// placement, view selection and the tests.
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
