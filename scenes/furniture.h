// Furniture: >= 30 categories, each with a few procedural shape variants built from boxes and
// cylinders (a bed has legs, a frame, a mattress, a blanket, pillows and a headboard; a
// chair has legs, a seat and a back), and the placement rules by room type: against walls,
// nothing inside the clear zone in front of a door (1 m deep, both sides), no overlaps, and
// every door of a room still reachable by the agent (a capsule of radius 0.25 m; placement
// checks with 0.30 m on the same 5 cm grid the tests use, so it is conservative), and no
// pocket of floor the agent fits on but cannot reach (behind a bed, between a wardrobe and
// a corner).
//
// The kinds (names, variants, sizes, paints, geometry) are one table in
// scenes/furniture_kinds.h; placement is scenes/furniture_placement.cpp; the occupancy grid
// it checks with is scenes/room_grid.h.
#pragma once

#include "assets/scene_builder.h"
#include "scenes/floor_plan.h"
#include "scenes/house_style.h"
#include "scenes/rng.h"
#include "scenes/room_grid.h"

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

// The frame of an item turned by `quarter`: the world direction its front faces, the
// direction of its local +x, and its plan rectangle when centred at `c`.
inline Vec2 frontDir(int quarter) {
  static const Vec2 f[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  return f[quarter & 3];
}
inline Vec2 rightDir(int quarter) { return frontDir((quarter + 3) & 3); }
inline Rect footprintAt(const Vec2& c, int quarter, float w, float d) {
  const float hx = (quarter & 1) ? 0.5f * d : 0.5f * w, hy = (quarter & 1) ? 0.5f * w : 0.5f * d;
  return {c.x() - hx, c.y() - hy, c.x() + hx, c.y() + hy};
}

// Clearance radius used by placement.
constexpr float kPlacementRadius = 0.30f;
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

}  // namespace emnav::scenes
