// The semantics sidecar `<mesh>.semantics.json`: names objects and regions for any mesh.
//
// {
//   "version": 1,
//   "objects": [ {"id": 1, "name": "bed_0", "category": "bed", "region": 2,
//                 "node": "bed_0",                       // match by node name, or
//                 "triangles": [[first, last_exclusive]],  // by triangle ranges (import order)
//                 "bbox": [[xmin, ymin, zmin], [xmax, ymax, zmax]] } ],
//   "regions": [ {"id": 0, "label": "kitchen", "name": "kitchen_0", "level": 0,
//                 "floor_z": 0.0, "height": 2.7, "polygon": [[x, y], ...]} ]
// }
// Coordinates are in emnav's frame (z up, metres), after the importer's axis change.
#pragma once

#include "assets/scene.h"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::assets {

std::filesystem::path sidecarPath(const std::filesystem::path& mesh);

nlohmann::json semanticsToJson(const Scene& scene);
void writeSemantics(const Scene& scene, const std::filesystem::path& path);

// The sidecar's "regions" list (also what `emnav import --regions FILE` reads): region i is
// {"label", "name"?, "level"?, "floor_z"?, "height"?, "polygon": [[x, y], ...] (3 or more)};
// throws emnav::Error naming the file, the entry and the field.
std::vector<Region> readRegions(const nlohmann::json& regions, const std::string& file);

// Applies a sidecar to a scene whose triangles came from the importer. `node_of_triangle`
// gives each triangle's node name (may be empty). Throws emnav::Error naming the sidecar
// file, the entry index and the field for malformed entries.
void applySemantics(const nlohmann::json& sidecar, const std::string& sidecar_file,
                    const std::vector<std::string>& node_of_triangle, Scene& scene);

}  // namespace emnav::assets
