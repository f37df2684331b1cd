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

}  // namespace emnav::tools
