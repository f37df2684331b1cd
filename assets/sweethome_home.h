// Sweet Home 3D's Home.xml (the file format since version 5.3, inside every .sh3d and as the
// example homes in its jar) read into plain data: levels, walls, rooms and pieces, in the
// file's own plan units (centimetres; x right, y DOWN the screen) and radians. Building the
// scene from it is sweethome_scene.h's job.
#pragma once

#include "assets/scene.h"

#include <array>
#include <string>
#include <vector>

namespace emnav::assets {

struct SweetHomeLevel {
  std::string id, name;
  float elevation = 0, floor_thickness = 12, height = 250;  // cm
  int elevation_index = 0;
  bool visible = true;  // hidden levels are imported too, and marked
};

struct SweetHomeWall {
  std::string level;
  Vec2 start, end;           // plan cm
  float thickness = 10;      // cm
  float height = -1;         // cm; -1: the home's wallHeight
  float height_at_end = -1;  // cm; -1: as at the start (a sloping wall otherwise)
  float arc_extent = 0;      // radians; a round wall when non-zero
  bool joined_start = false, joined_end = false;
  int line = 0;
};

struct SweetHomeRoom {
  std::string level, name;   // name may be empty
  std::vector<Vec2> points;  // plan cm, 3 or more
  bool floor_visible = true, ceiling_visible = true;
  bool has_floor_color = false, has_ceiling_color = false;  // floorColor, ceilingColor (linear)
  Vec3 floor_color = Vec3::Ones(), ceiling_color = Vec3::Ones();
  int line = 0;
};

struct SweetHomePiece {
  std::string level, catalog_id, name, model;
  float x = 0, y = 0, elevation = 0, angle = 0;  // centre in plan cm; elevation above its level
  float pitch = 0, roll = 0;                     // tilts about the width and depth axes (radians)
  float width = 0, depth = 0, height = 0;        // cm
  bool mirrored = false, visible = true, door_or_window = false;
  std::array<float, 9> model_rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  std::string staircase_cutout;  // SVG path in the unit square of the footprint; "" for none
  bool has_color = false;
  Vec3 color = Vec3::Ones();  // the piece's one colour (linear 0..1) when has_color
  int line = 0;
};

struct SweetHome {
  std::string file;                    // for messages
  float wall_height = 250;             // cm, for walls without a height
  std::vector<SweetHomeLevel> levels;  // empty: one implicit level at elevation 0
  std::vector<SweetHomeWall> walls;
  std::vector<SweetHomeRoom> rooms;
  std::vector<SweetHomePiece> pieces;  // furniture groups flattened; invisible pieces kept

  // Level index for a level id ("" = the first); -1 when the home has no levels.
  int levelIndex(const std::string& id) const;
  float levelElevation(const std::string& id) const;  // cm
  float levelHeight(const std::string& id) const;     // cm
};

// Parses Home.xml text. Throws emnav::Error("FILE:LINE: problem") for malformed XML, a room
// with fewer than 3 points, a wall or piece without coordinates, non-finite numbers, a
// reference to an unknown level.
SweetHome parseSweetHomeXml(const std::string& xml, const std::string& file);

// The points of a `staircaseCutOutShape` (SVG path data: M/L/H/V/Z, absolute or relative,
// curves flattened to their end points) in the unit square; throws emnav::Error on syntax.
std::vector<std::vector<Vec2>> parseSvgPath(const std::string& d, const std::string& where);

}  // namespace emnav::assets
