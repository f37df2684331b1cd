// The pieces floor plans are made of, shared by the classic generator (floor_plan.cpp) and the
// homes generator (home_layout.cpp): room programs and sizes, the area-weighted split of a
// rectangle into rooms, shared walls, the door tree, and adding rooms and doors to a plan.
#pragma once

#include "assets/stair_rules.h"
#include "scenes/floor_plan.h"

#include <utility>
#include <vector>

namespace emnav::scenes::plan_parts {

struct Want {
  RoomType type;
  float area;
};

float roundTo(float v, float step);

// Room types drawn by weight until `types` holds n of them; each type at most `cap` more times.
struct RoomTypeDraw {
  RoomType t;
  double w;
  int cap;
};
void drawRoomTypes(std::vector<RoomTypeDraw>& pool, int n, Rng& rng, std::vector<RoomType>& types);

float roomArea(RoomType t, Rng& rng);
float minDimension(RoomType t);

// Recursive area-weighted split of r into one cell per id (cells[id]), the squarest of a small
// search; returns the summed cost (aspect ratios, +20 per room narrower than its minimum).
float splitRooms(const std::vector<int>& ids, const std::vector<Want>& rooms, const Rect& r, Rng& rng,
                 std::vector<Rect>& cells);

struct Adjacency {
  int a, b;            // a at smaller coordinate across the line
  bool vertical;       // line x = c
  float line, lo, hi;  // shared interval along the line
};
// Shared walls of at least min_len between cells.
std::vector<Adjacency> adjacencies(const std::vector<Rect>& cells, float min_len);

// A spanning tree of doors over shared walls of at least min_len (hubs first, leaf rooms stay
// leaves), plus up to two loops between public rooms. Rooms `joined` (open links: an open
// plan, a corridor's turn) count as one and get no door between them. False when no tree exists.
bool chooseDoors(const std::vector<Rect>& cells, const std::vector<RoomType>& types, float min_len, Rng& rng,
                 std::vector<Adjacency>& out, const std::vector<std::pair<int, int>>& joined = {});

void addRoom(FloorPlan& plan, RoomType type, const Rect& cell, int level, std::vector<int>& per_type);
int pushDoor(FloorPlan& plan, Door d);
// A door somewhere along the shared wall `ad` (room indices already the plan's).
void addDoor(FloorPlan& plan, const Adjacency& ad, int level, float margin, Rng& rng);

// Stairs as building codes make them (inside assets/stair_rules.h's ranges).
constexpr float kMaxRiser = 0.185f;  // building codes: <= 0.19 m
constexpr float kTread = 0.28f;      // >= 0.26 m
static_assert(kMaxRiser >= assets::kStairRiseMin && kMaxRiser <= assets::kStairRiseMax &&
                  kTread >= assets::kStairGoingMin && kTread <= assets::kStairGoingMax,
              "the generator's stairs are stairs by assets/stair_rules.h");

}  // namespace emnav::scenes::plan_parts
