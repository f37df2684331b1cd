// Floor plans as data: rooms (rectangular cells with a type, a level and their doors), doors
// and openings between rooms, stairs. The generators that make them: layouts.h.
//
// Geometry: a room's `cell` runs to the wall centrelines, so the cells of one level tile the
// footprint and every floor point belongs to exactly one room (the semantics polygon is
// the cell). Walls are `wall_thickness` thick and centred on the cell edges; the walkable
// `interior` is the cell shrunk by half a wall on every side. A door is a gap in one wall
// line, `door_width` wide along it and `door_height` high.
//
// Storeys: a stairs room of the storey a flight rises from spans up to the storey it arrives
// at (no floor of that storey over it: the stairwell opening), with a door or opening at its
// foot and one where it arrives (classic_layout.h, home_layout.h say where).
#pragma once

#include "scenes/rng.h"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace emnav::scenes {

using Vec2 = Eigen::Vector2f;

enum class RoomType {
  kLivingRoom,
  kKitchen,
  kDiningRoom,
  kBedroom,
  kBathroom,
  kToilet,
  kOffice,
  kHallway,
  kLaundryRoom,
  kCloset,
  kEntryway,
  kStairs,
  kTerrace,  // outdoor (the homes generator's): walkable, no ceiling, a railing round it
  kBalcony
};
constexpr int kRoomTypeCount = 14;
// R2R / Matterport-style region label: "living room", "kitchen", ...
const char* roomLabel(RoomType t);
// Rooms reached through one door only (a bathroom is not a corridor).
bool isLeafRoom(RoomType t);
// Terraces and balconies: no ceiling, a railing instead of walls.
bool isOutdoorRoom(RoomType t);

struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  float area() const { return width() * height(); }
  Vec2 center() const { return {0.5f * (x0 + x1), 0.5f * (y0 + y1)}; }
  Rect shrunk(float m) const { return {x0 + m, y0 + m, x1 - m, y1 - m}; }
  bool contains(const Vec2& p) const { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; }
  // Interiors intersect by more than eps in both axes (touching does not count).
  bool overlaps(const Rect& o, float eps = 1e-4f) const {
    return x0 < o.x1 - eps && o.x0 < x1 - eps && y0 < o.y1 - eps && o.y0 < y1 - eps;
  }
  float distanceTo(const Vec2& p) const;  // 0 inside
};

// The sides of a rectangle: 0 south (y0), 1 east (x1), 2 north (y1), 3 west (x0).
inline bool alongX(int side) { return side == 0 || side == 2; }
// Side `side`'s line: its y on the south and north sides, its x on the east and west.
inline float sideLine(const Rect& r, int side) { return side == 0 ? r.y0 : side == 1 ? r.x1 : side == 2 ? r.y1 : r.x0; }
// The plan direction across side `side`, into the rectangle.
inline Vec2 inwardNormal(int side) {
  return side == 0 ? Vec2(0, 1) : side == 1 ? Vec2(-1, 0) : side == 2 ? Vec2(0, -1) : Vec2(1, 0);
}

// The stretches of side `side` of c (0 south, 1 east, 2 north, 3 west) that rects in `others`
// touch from across it (in their order), and the rest of that side (sorted): where a room meets
// the house and where it is outside.
using Stretches = std::vector<std::pair<float, float>>;
Stretches touchedStretches(const Rect& c, int side, const std::vector<Rect>& others);
Stretches untouchedStretches(const Rect& c, int side, Stretches touched);

// A window in one of a room's walls (`gen-houses --light homes`, house_lighting.h).
struct Window {
  int room = -1;
  int side = 0;          // of the room: 0 south, 1 east, 2 north, 3 west
  float lo = 0, hi = 0;  // span along the wall line (x on south/north, y on east/west)
  float z0 = 0, z1 = 0;  // sill and head, world heights
};

struct Door {
  int room_a = -1, room_b = -1;  // room indices; a is left/below of the wall line
  int level = 0;                 // the door's floor is at level * FloorPlan::storeyHeight()
  bool vertical = false;         // the wall line is x = line (door spans y in [lo, hi]); else y = line
  float line = 0;
  float lo = 0, hi = 0;
  float height = 2.05f;
  // An opening with no leaf, frame or lintel, wall to wall and floor to ceiling: the rooms of
  // an open plan (each its own region, as Matterport's regions split one).
  bool open = false;
  Vec2 center() const { return vertical ? Vec2(line, 0.5f * (lo + hi)) : Vec2(0.5f * (lo + hi), line); }
  // The opening through the wall band (thickness t), as a rectangle in plan.
  Rect opening(float t) const;
  // The zone that must stay clear in front of the door on room `room`'s side: `depth`
  // metres deep from the wall face and `margin` wider than the opening on each side.
  Rect clearZone(int room, float t, float depth = 1.0f, float margin = 0.1f) const;
};

struct Room {
  int index = 0;
  RoomType type = RoomType::kLivingRoom;
  std::string label;  // roomLabel(type)
  std::string name;   // unique: "bedroom_1"
  int level = 0;
  Rect cell;      // to the wall centrelines
  Rect interior;  // walkable, inside the wall faces
  float floor_z = 0.0f;
  std::vector<int> doors;  // indices into FloorPlan::doors
  // Floor to ceiling when set (the homes generator's stairwells: to the floor above when a flight
  // rises from the storey above too, which then has no ceiling between); 0: by type
  // (FloorPlan::roomHeight).
  float height = 0.0f;
  bool floor = true, ceiling = true;  // false: open to the stair's flights below or above
};

struct FloorPlanParams {
  // "classic": a rectangle cut by a straight hallway, one door per room (the generator of the
  // first experiments, kept so that they reproduce); "homes": laid out like real homes
  // (home_layout.h).
  std::string generator = "classic";
  int min_rooms = 5;
  int max_rooms = 12;
  // classic: 1 or 2 (with 2, min/max rooms count per floor, at least 5); homes: 1 to 3, or 0
  // for a number drawn per house (home_layout.h).
  int floors = 1;
};

// A straight stair climbing along x inside the stairs room's interior: a bottom landing
// at the foot door, then `risers` risers of `riser` metres; the treads between them are
// `tread` deep and the last riser ends at the top door's threshold on the upper floor.
struct Stair {
  int room = -1;                      // the stairs room (level 0)
  int foot_room = -1, top_room = -1;  // hallway at the foot door (level 0), at the top door (level 1)
  int foot_door = -1, top_door = -1;
  int dir = 1;  // +1 climbs towards +x, -1 towards -x
  int risers = 0;
  float riser = 0, tread = 0, width = 0;
  float z0 = 0, z1 = 0;   // foot and top floor heights
  float first_riser = 0;  // x of the first riser; riser k (1-based) at first_riser + dir (k-1) tread
  float y0 = 0, y1 = 0;   // the treads' extent across
  Rect opening;           // the stairwell opening in the upper floor slab
  // Top of the walking surface at x: z0 before the first riser, z1 beyond the last.
  float heightAt(float x) const;
  Rect run() const;  // plan rectangle of the treads
  // The homes generator's stairs (home_layout.h): "straight", "U", "L", "winder" or "spiral",
  // each tread's plan rectangle (a wedge: `poly`, convex, counter-clockwise, with `r` its bounds) and
  // top (a landing is a tread); empty for the classic straight stair above.
  std::string shape = "straight";
  struct Tread {
    Rect r;
    float top;
    std::vector<Vec2> poly;
  };
  std::vector<Tread> treads;
  Rect arrival;                    // the floor at z1 inside the stairwell where the flight arrives (area 0: none)
  std::vector<Vec2> arrival_poly;  // ... or this convex polygon (a spiral's)
};

struct FloorPlan {
  Rect footprint;
  float wall_height = 2.8f;  // floor to ceiling
  float wall_thickness = 0.15f;
  float door_width = 1.0f;
  float door_height = 2.05f;
  int levels = 1;
  float slab_thickness = 0.2f;  // between a ceiling and the floor above
  float storeyHeight() const { return wall_height + slab_thickness; }
  // Floor to ceiling of a room: the stairs room spans both storeys.
  float roomHeight(const Room& r) const {
    if (r.height > 0) return r.height;
    return r.type == RoomType::kStairs ? storeyHeight() + wall_height : wall_height;
  }
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<Stair> stairs;  // one per storey above the ground
  std::string generator = "classic";
  std::string shape = "rectangle";  // the footprint: rectangle, L, T or U (homes)
  // Clear width that furniture leaves between the doors of a room with more than one (a room
  // walked through to reach another: a bedroom before its en-suite, a hallway). The classic
  // generator's 0.6 m is what one-door rooms keep to their door too.
  float route_width = 0.6f;
  int attempts = 0;  // layouts tried before one met every rule (for the record)
};

// The doors in the wall of room r's side `side` (indices into plan.doors, in r.doors' order).
std::vector<int> doorsOnSide(const FloorPlan& plan, const Room& r, int side);

}  // namespace emnav::scenes
