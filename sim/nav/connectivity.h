// The Matterport connectivity format (`<scan>_connectivity.json`) and emnav's sidecar.
//
// Connectivity: a JSON list, one entry per viewpoint:
//   {image_id, pose[16] (row-major camera-to-world, z up, metres), included, visible[n],
//    unobstructed[n], height}
// As the official R2R code (`load_nav_graphs`), a viewpoint is a node only if it is included
// and has at least one unobstructed link to another included viewpoint; edges come from
// `unobstructed` (made symmetric) and weigh the euclidean distance between pose translations.
//
// Sidecar `<scan>_graph.json` (emnav's extras, so the connectivity file stays valid for
// other tools):
//   {"version": 1, "scan": str, "scene": str, "params": {...},
//    "rooms": [{"index": int, "name": str, "label": str, "level": int}],
//    "nodes": [{"image_id": str, "room": int, "floor": int}]}
#pragma once

#include "sim/nav/nav_graph.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::sim {

struct RoomInfo {
  int index = -1;  // index into the scene's regions
  std::string name, label;
  int level = 0;
};

struct GraphSidecar {
  std::string scene;                                 // mesh file the graph was extracted from
  nlohmann::json params = nlohmann::json::object();  // extraction parameters (spacing, seed, ...)
  std::vector<RoomInfo> rooms;
  nlohmann::json units;  // the dwellings' nodes and largest shares (dwellings.h); null: not written
};

// The scan name of a mesh: the folder's name for a house folder's DIR/NAME/house.<ext> (the
// layout gen-houses writes), else the file's stem ("scans/kitchen.obj" -> "kitchen").
std::string scanNameOfMesh(const std::filesystem::path& mesh);

// "path/to/17DRP5sb8fy_connectivity.json" -> "17DRP5sb8fy".
std::string scanFromConnectivityFile(const std::filesystem::path& file);
std::filesystem::path connectivityPath(const std::filesystem::path& dir, const std::string& scan);
std::filesystem::path sidecarPath(const std::filesystem::path& dir, const std::string& scan);

// Parses a connectivity list; `file` and `scan` are for messages and the graph's name.
// Throws emnav::Error("FILE: entry N (image_id): problem") for malformed entries.
NavGraph parseConnectivity(const nlohmann::json& j, const std::string& file, const std::string& scan);
// Reads FILE; the scan name comes from the file name. When `<scan>_graph.json` lies next to
// it, node rooms and floors are read from it (and returned in `sidecar` if given).
NavGraph readConnectivity(const std::filesystem::path& file, GraphSidecar* sidecar = nullptr);

nlohmann::json connectivityToJson(const NavGraph& g);
nlohmann::json sidecarToJson(const NavGraph& g, const GraphSidecar& extras);
// Writes DIR/<scan>_connectivity.json and DIR/<scan>_graph.json atomically.
void writeGraph(const NavGraph& g, const std::filesystem::path& dir, const GraphSidecar& extras = {});

// Loads every `*_connectivity.json` in DIR (or only `scans` when non-empty; a missing one
// is an error naming it), keyed by scan name.
std::map<std::string, NavGraphPtr> loadGraphs(const std::filesystem::path& dir,
                                              const std::vector<std::string>& scans = {});

// The camera-to-world pose emnav writes for a camera at `position` looking along +y
// (MatterSim's heading 0), in Matterport's camera axes (x right, y down, z forward).
Eigen::Matrix4f cameraPose(const Vec3& position);

}  // namespace emnav::sim
