// Rooms for a mesh that names none: each level's walkable floor split at doorways and narrow
// passages, the distance-transform method of Bormann et al., "Room Segmentation: Survey,
// Implementation, and Analysis" (ICRA 2016), with a saddle rule instead of one global
// threshold. Pure geometry on the Scene's triangles (no renderer); plan cells of `cell` metres.
//   1. Levels: upward-facing triangles (normal within 25 degrees of +z), their area binned by
//      height (5 cm); a bin holding `level_min_area` or more is a floor level unless a larger
//      one lies within `level_separation` (table tops, beds and steps are not levels).
//   2. Per level at height z, cells over the plan: floor = under an upward triangle within
//      `floor_tolerance` of z; wall = under a steep triangle (within 30 degrees of vertical)
//      between z + `wall_low` and z + `wall_high` (above furniture, below door heads, so that
//      doorways stay open); overhead = under a non-steep triangle between z + `overhead_low`
//      and z + `wall_high`, or a sloped one of 1 m² or more lower down (a roof coming down);
//      blocked = under anything between z + `walk_low` and z + `walk_high`; covered = under a
//      non-steep surface between z + `wall_high` and z + `cover_height` (a ceiling, a roof, the
//      next level's floor), opened by a disc of `min_cover_width` (a lintel or a wall's top is
//      no cover). The rooms' space is free = floor, not wall, not overhead; the void = none of
//      these.
//      Furniture is not an obstacle here: as one (blocked cells not free), beds, sofas and
//      tables narrow rooms into passages that split them (20 generated houses, door_half_width
//      0.55: 64 of 172 rooms matched at IoU 0.7, against 170 with walls only); roof beams
//      crossing the wall band would split an attic into strips without the overhead rule.
//   3. D = Euclidean distance of each free cell to the nearest cell that is not free, or that
//      is free on the other side of the cover's edge.
//   4. Flood from the largest D down (union-find over 4-neighbours). Where two basins meet at a
//      saddle of distance s, they stay apart when s <= `door_half_width` (a doorway or a passage
//      up to twice that wide) and each basin rises `min_prominence` above s over
//      `min_core_area` or more; otherwise they merge (alcoves, wide openings). Covered and
//      uncovered cells never share a basin: the building ends where its cover does (a garage's
//      2.6 m door opening on its driveway, a glass front on a terrace).
//   5. Segments under `min_room_area` join the neighbour they share the most border with
//      (dropped if none: pockets inside walls); a segment whose border runs more than
//      `max_open_border` along the void around the building (the void reached from the plan's
//      edge, not a stairwell inside, and open ground already dropped) is open ground (the
//      ground slab, a terrace, the strip under the eaves) and dropped, and so is one nowhere
//      `min_room_width` wide (the tops of walls under no ceiling).
//   6. Floor under a low roof (overhead, not wall) goes to the nearest segment; each segment's
//      outer outline (holes ignored), simplified within `simplify`, becomes a Region: label
//      "unknown", name room_N (numbered by level, then from the south-west), the level (counting
//      only levels that hold rooms), its floor height and the height up to the next level found
//      (or the scene's top).
//   Furniture (the categories of furniture_categories.h, "furniture") is left out of the wall
//      and overhead bands: a 2 m wardrobe's sides reach the wall band, but a wardrobe does not
//      divide a room, and a pendant lamp is no low ceiling (as one, it left two passages
//      beside it in a 2.4 m room, which split there).
//   Doors and windows: the footprint of every door and window object (categories "door" and
//      "window": IfcDoor, Sweet Home 3D's doors and French windows, door_* nodes) on the level
//      is wall too, so a door marks a room's edge however wide its opening (a 1.3 m double door
//      between a corridor and a living room), unless it is wider than `max_door_width` (a 2.7 m
//      arch is an opening within one room).
// Limits: rooms that no wall or door separates (an open-plan kitchen, dining and living room; a
// hallway open to them) come out as one segment; a stairwell's flight is not floor (its room is
// the floor at its foot); open ground (terraces, balconies open to the outside) is dropped.
// Measured (region_match.h, `emnav import --segment-rooms`, tools/measure-room-segmentation.sh),
// rooms at IoU >= 0.7: the 9 Sweet Home 3D example homes 70 of their 84 rooms with a floor
// (83 %; the misses: open plans, two terraces and a roof of open ground, an attic under its
// roof); FZK-Haus 4 of 7 (its hallway, kitchen and living room are one open space); generated
// houses (gen-houses --seed 1, 20 houses) 172 of 172, two-storey ones (--floors 2 --seed 7,
// 10 houses) 173 of 183 (the misses: stairs rooms).
// The rules were found on the Sweet Home 3D homes' failures, so 83 % is a development figure;
// the FZK-Haus and the generated houses are the check that they hold elsewhere. Sweet Home 3D,
// step by step: 55 of 84 before the lamp rule, 65 with it, 66 with windows and arches, 69 with
// the cover and 0.5 m² closets (was 1 m²), 70 with lintels no cover. Earlier, door_half_width
// 0.6 was the best of 0.55-0.75 (0.55: 43 Sweet Home 3D rooms of 90, 170 generated); a wall
// band at 0.6 m (furniture as walls) matched 28 and 132.

#pragma once

#include "assets/scene.h"

#include <string>
#include <vector>

namespace emnav::assets {

struct RoomSegmentationConfig {
  float cell = 0.05f;             // m; coarser automatically for scenes over 200 m across
  float level_min_area = 4.0f;    // m² of upward floor at one height
  float level_separation = 1.5f;  // m between levels
  float floor_tolerance = 0.25f;  // m: floor steps and thresholds within this count as the level
  float walk_low = 0.2f;          // m above the floor: the band where anything blocks walking
  float walk_high = 1.8f;         //   (blocked cells are no void, and no open ground beyond)
  float wall_low = 1.85f;         // m above the floor: the band where walls still stand
  float wall_high = 1.95f;        //   and doorways are open
  float overhead_low = 1.2f;      // m: a non-steep surface from here to wall_high is a low ceiling
  float door_half_width = 0.6f;   // m: saddles up to this (passages up to 1.2 m wide) split
  float min_prominence = 0.1f;    // m a room's core rises above the saddle
  float min_core_area = 0.1f;     // m² of a room's core above the saddle
  float min_room_width = 0.6f;    // m: narrower segments (wall tops, ledges) are no rooms
  float min_room_area = 0.5f;     // m²: smaller segments join a neighbour (a closet is 1 m²)
  float max_open_border = 0.5f;   // share of a segment's border on void: open ground, dropped
  float simplify = 0.075f;        // m: outline simplification tolerance
  bool doors_split = true;        // doors' and windows' footprints are walls: they mark a room's edge
  float cover_height = 8.0f;      // m above the floor: surfaces up to here cover it (indoors)
  float min_cover_width = 0.5f;   // m: narrower cover (lintels, wall tops) is none
  float max_door_width = 2.0f;    // m: a wider "door" (an arch) is an opening, no edge
};

struct RoomSegmentationReport {
  std::vector<float> level_z;  // floor height per level found
  int open_dropped = 0;        // segments dropped as open ground
  int narrow_dropped = 0;      // segments dropped as narrower than min_room_width
  int small_merged = 0;        // segments under min_room_area joined to a neighbour (or dropped)
  float cell = 0.0f;           // the cell size used
};

// The rooms of `scene` by the method above, ids 0..N-1, in the order named. Throws nothing;
// a scene without a level (no upward floor of level_min_area) gives no rooms.
std::vector<Region> segmentRooms(const Scene& scene, const RoomSegmentationConfig& cfg = {},
                                 RoomSegmentationReport* report = nullptr);

}  // namespace emnav::assets
