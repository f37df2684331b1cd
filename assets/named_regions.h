// Regions (rooms) from a mesh's own naming, for meshes without a semantics sidecar:
//   - nodes named room_<Name> or floor_<Name> (Sweet Home 3D's OBJ export, hand-made
//     scenes): the node is the room's floor, the region's outline is the outline of its
//     upward-facing triangles;
//   - IFC spaces (IfcSpace_<Name>_<GlobalId> nodes, whose volumes the importer keeps out of
//     the rendered geometry): the outline of the volume's bottom faces, its height, and the
//     room's name from the IFC text (the LongName, ifc_text.h).
// Labels come from the name through room_types.h ("unknown" when no type matches); region
// names are the rooms' own names, made unique; levels number the distinct floor heights from
// the lowest (1 m apart at least).
#pragma once

#include "assets/scene.h"

#include <array>
#include <string>
#include <vector>

namespace emnav::assets {

struct RegionShape {
  std::string name;  // the room's name ("Küche", "Bedroom")
  std::vector<std::array<Vec3, 3>> triangles;
  bool volume = false;    // a space's volume (height from it) rather than a floor
  bool external = false;  // outdoor whatever its name says (IFC .EXTERNAL.)
  std::string zone;       // the file's dwelling it belongs to (IfcZone), "" none
};

// "Kitchen" for a node named room_Kitchen / floor_Kitchen / Room-Kitchen (any case); "" for
// other names and for generic rests that name no room ("floor_0", "Floor_Mesh": node_names.h).
std::string roomNameOfNode(const std::string& node_name);

// The outline (counter-clockwise, the largest boundary loop) of the horizontal triangles
// within 5 cm of the lowest of them; empty when there are none. `floor_z` gets their height,
// `top_z` the highest vertex of all the triangles.
std::vector<Vec2> floorOutline(const std::vector<std::array<Vec3, 3>>& triangles, float* floor_z = nullptr,
                               float* top_z = nullptr);

// A room's floor outline as a file gives it (Sweet Home 3D's room polygons, IFC spaces).
struct RoomOutline {
  std::string name;  // "" for an unnamed room
  std::vector<Vec2> polygon;
  float floor_z = 0;
  float height = -1;  // floor to ceiling; -1: Region's default
  bool external = false;
  std::string zone;
};

// Appends a region per outline of 0.25 m² or more (others are reported in `warnings`):
// labels from the names (room_types.h; "unknown" when none matches, "outdoor" for an external
// room of no outdoor type), names made unique, levels numbered by floor height from the
// lowest (a new level 1 m or more above the previous one).
void addRoomRegions(Scene& scene, const std::vector<RoomOutline>& rooms, std::vector<std::string>* warnings);

// Appends a region per shape with an outline of 3 points or more and an area of at least
// 0.25 m² (others are reported in `warnings`).
void addNamedRegions(Scene& scene, const std::vector<RegionShape>& shapes, std::vector<std::string>* warnings);

}  // namespace emnav::assets
