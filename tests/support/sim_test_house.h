// A small house built in code for the sim tests, with walls, doors and furniture at known
// coordinates (so tests can check graphs and motion analytically).
//
//   y=8 +-----------+-----------+
//       |           |     C     |    A: x 0..5, y 0..8  ("living_room", table)
//       |     A     +--[door]---+    B: x 5..10, y 0..4 ("bedroom", wardrobe)
//       |   table   |     B     |    C: x 5..10, y 4..8 ("kitchen", counter)
//       |         [door]        |    doors: x=5 wall at y 1.5..2.5; y=4 wall at x 7..8
//   y=0 +-----------+-----------+    walls 0.1 m (interior) / 0.2 m (outer), 2.7 m high
//      x=0         x=5        x=10   door lintels at 2.1 m
#pragma once

#include "assets/scene.h"

#include <vector>

namespace emnav::test {

struct Rect {  // an axis-aligned solid box
  float x0, y0, x1, y1, z0, z1;
};

struct TestHouse {
  assets::Scene scene;
  std::vector<Rect> solids;  // walls (below the lintels) and furniture, all taller than 0.5 m
};

struct TestHouseOptions {
  bool closed_door = false;  // the A|B door in the x=5 wall is walled up (A cut off from B and C)
  bool ceiling = true;       // the ceiling slab (meshes exported without ceilings have none)
  bool regions = true;       // the three rooms as regions
  float ground = 0.0f;       // a ground slab reaching this far (m) beyond the outer walls
};
TestHouse makeTestHouse(const TestHouseOptions& options);
inline TestHouse makeTestHouse(bool closed_door = false) {
  TestHouseOptions o;
  o.closed_door = closed_door;
  return makeTestHouse(o);
}

// Distance from point (x, y) to a rectangle in xy (0 inside).
float distanceToRect(float x, float y, const Rect& r);
// Shortest distance between segment (a, b) and a rectangle in xy (0 when they intersect).
float segmentRectDistance(float ax, float ay, float bx, float by, const Rect& r);

}  // namespace emnav::test
