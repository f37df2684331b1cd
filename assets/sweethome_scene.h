// Sweet Home 3D homes as Scenes: a .sh3d file (a zip holding Home.xml and its models) or a
// bare Home.xml whose models are the default catalog's, read from Debian's sweethome3d jar.
//   walls     solid, their doors' and windows' openings cut; doors (and French windows down
//             to the floor) are passable: their frames are built, not their closed leaves
//   rooms     floors (and ceilings) from the room polygons in their floorColor / ceilingColor,
//             minus staircases' cut-out shapes,
//             so stairs lead through to the level above; each room a region named as in the
//             file (unnamed rooms are regions of type unknown), on its level's elevation
//   pieces    each furniture model fitted to the piece's width, depth and height, mirrored,
//             turned by its angle and placed at x, y and elevation (Sweet Home 3D's own
//             rule); its category from its name, else its catalog id, else "furniture"; a
//             model that cannot be found or read becomes its box, with a warning
//   levels    every level, hidden ones too (marked in SweetHomeLevelInfo)
// Frame: plan (x, y down the screen, cm) -> emnav (x, -y, elevation) in metres, a rotation:
// the home is not mirrored (sweethome_walls.h fromPlan).
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::assets {

struct SweetHomeLevelInfo {
  std::string name;
  float elevation = 0, height = 2.5f;  // metres
  bool visible = true;
};

struct SweetHomeImport {
  Scene scene;
  std::vector<SweetHomeLevelInfo> levels;
  std::size_t rooms_in_file = 0;  // <room> elements
  // Rooms whose floor is hidden (floorVisible="false"): a ceiling drawn over other rooms or a
  // void, with no floor to stand on, so no region.
  std::size_t rooms_floorless = 0;
  std::size_t pieces_in_file = 0;  // visible pieces, doors and windows included
  std::size_t models_missing = 0;  // pieces built as boxes
  // Each placed model's triangles measured along the piece's own axes against Home.xml's x,
  // y, angle, width, depth, elevation and height (a placement check, from the geometry):
  std::size_t footprints_checked = 0;
  std::size_t footprints_off = 0;  // more than 2 cm off on some side
  float footprint_worst = 0;       // metres, the largest deviation of any side
};

// Debian's sweethome3d jar (/usr/share/sweethome3d/sweethome3d.jar), or "" when absent;
// EMNAV_SWEETHOME_CATALOG, when set, instead ("" for none).
std::filesystem::path defaultSweetHomeCatalog();

// True for a .sh3d file, or an .xml file whose root element is <home>.
bool isSweetHomeFile(const std::filesystem::path& path);

// Throws emnav::Error("FILE: problem") for a corrupt .sh3d, a .sh3d without Home.xml (saved
// by a Sweet Home 3D older than 5.3), malformed Home.xml (sweethome_home.h) or a home with
// no walls, rooms or furniture. `catalog` is where a bare Home.xml's models are looked up
// ("" = defaultSweetHomeCatalog()).
SweetHomeImport loadSweetHome(const std::filesystem::path& path, const std::filesystem::path& catalog,
                              std::vector<std::string>* warnings);

}  // namespace emnav::assets
