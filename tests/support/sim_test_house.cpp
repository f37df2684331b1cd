#include "tests/support/sim_test_house.h"

#include "assets/scene_builder.h"

#include <algorithm>
#include <cmath>

namespace emnav::test {

using assets::Vec2;
using assets::Vec3;

TestHouse makeTestHouse(const TestHouseOptions& o) {
  const bool closed_door = o.closed_door;
  assets::SceneBuilder b;
  const int wall = b.addMaterial("wall", Vec3(0.8f, 0.8f, 0.75f));
  const int floor = b.addMaterial("floor", Vec3(0.5f, 0.35f, 0.2f));
  const int wood = b.addMaterial("wood", Vec3(0.4f, 0.25f, 0.1f));
  TestHouse h;
  const float H = 2.7f, lintel = 2.1f;
  auto solid = [&](const std::string& name, const std::string& cat, float x0, float y0, float x1, float y1, float z0,
                   float z1, int mat) {
    b.box(Vec3(x0, y0, z0), Vec3(x1, y1, z1), mat, b.addObject(name, cat));
    if (z0 < 0.5f && z1 > 0.5f) h.solids.push_back({x0, y0, x1, y1, z0, z1});
  };
  // Floor slab and ceiling slab.
  solid("floor", "floor", -0.2f, -0.2f, 10.2f, 8.2f, -0.1f, 0.0f, floor);
  if (o.ceiling) solid("ceiling", "ceiling", -0.2f, -0.2f, 10.2f, 8.2f, H, H + 0.1f, wall);
  if (o.ground > 0)
    solid("ground", "ground", -0.2f - o.ground, -0.2f - o.ground, 10.2f + o.ground, 8.2f + o.ground, -0.2f, -0.1f,
          floor);
  // Outer walls.
  solid("wall_s", "wall", -0.2f, -0.2f, 10.2f, 0.0f, 0.0f, H, wall);
  solid("wall_n", "wall", -0.2f, 8.0f, 10.2f, 8.2f, 0.0f, H, wall);
  solid("wall_w", "wall", -0.2f, 0.0f, 0.0f, 8.0f, 0.0f, H, wall);
  solid("wall_e", "wall", 10.0f, 0.0f, 10.2f, 8.0f, 0.0f, H, wall);
  // x = 5 wall with the A|B door at y 1.5..2.5.
  if (closed_door) {
    solid("wall_ab", "wall", 4.95f, 0.0f, 5.05f, 8.0f, 0.0f, H, wall);
  } else {
    solid("wall_ab_0", "wall", 4.95f, 0.0f, 5.05f, 1.5f, 0.0f, H, wall);
    solid("wall_ab_1", "wall", 4.95f, 2.5f, 5.05f, 8.0f, 0.0f, H, wall);
    solid("lintel_ab", "wall", 4.95f, 1.5f, 5.05f, 2.5f, lintel, H, wall);
  }
  // y = 4 wall (B|C) with a door at x 7..8.
  solid("wall_bc_0", "wall", 5.05f, 3.95f, 7.0f, 4.05f, 0.0f, H, wall);
  solid("wall_bc_1", "wall", 8.0f, 3.95f, 10.0f, 4.05f, 0.0f, H, wall);
  solid("lintel_bc", "wall", 7.0f, 3.95f, 8.0f, 4.05f, lintel, H, wall);
  // Furniture.
  solid("table_0", "table", 1.0f, 5.0f, 2.2f, 6.0f, 0.0f, 0.75f, wood);
  solid("wardrobe_0", "wardrobe", 9.4f, 0.0f, 10.0f, 1.6f, 0.0f, 2.0f, wood);
  solid("counter_0", "counter", 5.05f, 7.4f, 8.0f, 8.0f, 0.0f, 0.9f, wood);
  auto room = [&](const std::string& label, const std::string& name, std::vector<Vec2> poly) {
    assets::Region r;
    r.label = label;
    r.name = name;
    r.polygon = std::move(poly);
    b.addRegion(r);
  };
  if (o.regions) {
    room("living room", "living_room_0", {{0, 0}, {5, 0}, {5, 8}, {0, 8}});
    room("bedroom", "bedroom_0", {{5, 0}, {10, 0}, {10, 4}, {5, 4}});
    room("kitchen", "kitchen_0", {{5, 4}, {10, 4}, {10, 8}, {5, 8}});
  }
  h.scene = b.build();
  h.scene.source = closed_door ? "test_house_closed" : "test_house";
  return h;
}

float distanceToRect(float x, float y, const Rect& r) {
  const float dx = std::max({r.x0 - x, 0.0f, x - r.x1});
  const float dy = std::max({r.y0 - y, 0.0f, y - r.y1});
  return std::hypot(dx, dy);
}

namespace {

float pointSegment(float px, float py, float ax, float ay, float bx, float by) {
  const float vx = bx - ax, vy = by - ay;
  const float l2 = vx * vx + vy * vy;
  float t = l2 > 0 ? ((px - ax) * vx + (py - ay) * vy) / l2 : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  return std::hypot(px - (ax + t * vx), py - (ay + t * vy));
}

bool segmentsCross(float ax, float ay, float bx, float by, float cx, float cy, float dx, float dy) {
  auto orient = [](float px, float py, float qx, float qy, float rx, float ry) {
    return (qx - px) * (ry - py) - (qy - py) * (rx - px);
  };
  const float o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
  const float o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0));
}

}  // namespace

float segmentRectDistance(float ax, float ay, float bx, float by, const Rect& r) {
  if (distanceToRect(ax, ay, r) == 0.0f || distanceToRect(bx, by, r) == 0.0f) return 0.0f;
  const float cx[4] = {r.x0, r.x1, r.x1, r.x0}, cy[4] = {r.y0, r.y0, r.y1, r.y1};
  float d = std::min(distanceToRect(ax, ay, r), distanceToRect(bx, by, r));
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    if (segmentsCross(ax, ay, bx, by, cx[i], cy[i], cx[j], cy[j])) return 0.0f;
    d = std::min(d, pointSegment(cx[i], cy[i], ax, ay, bx, by));
  }
  return d;
}

}  // namespace emnav::test
