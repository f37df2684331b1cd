// `emnav import`'s rooms when the mesh names none, or when --segment-rooms withholds its own
// labels: the rooms segmented from the walkable floor (assets/room_segmentation.h), and, when
// true rooms were withheld, how well the segments match them (assets/region_match.h) - the
// measure of issue #18's quality bar on any labelled home (IFC spaces, room_<Name> floors, a
// --regions file, a generated house's sidecar).
#pragma once

#include "assets/scene.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::tools {

// Replaces scene.regions by the segmented rooms (objects and triangles reassigned). The
// regions it held are the truth the segments are scored against (none: no score). Returns
// house.json's "segmentation" entry; `lines` gets the summary to print.
nlohmann::json segmentImportedRooms(assets::Scene& scene, const std::string& why, std::vector<std::string>* lines);

// Rooms whose name gives no type get the type of their contents (assets/room_contents.h). With
// `withhold_names` every room is typed by its contents alone, and each room whose name gives a
// type is scored against it: the measure of typing rooms that name nothing, on homes whose rooms
// are named. Then every open plan is cut into a living and a kitchen zone (assets/room_zones.h).
// Returns house.json's "room_types" entry; `lines` gets the summary to print.
nlohmann::json typeRoomsByContents(assets::Scene& scene, bool withhold_names, std::vector<std::string>* lines);

}  // namespace emnav::tools
