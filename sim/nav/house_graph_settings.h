// Graph settings a house folder asks for: house.json's "graph_settings" (written by `emnav
// import`), applied wherever a command builds the graph of DIR/NAME/house.glb (`emnav graph`,
// gen-tasks' fallback when no graph exists). Flags the user gave win over them.
//
// Why imported homes ask for denser nodes than generated ones: at the builder's cover_ratio
// 0.7 (1.6 m of walking from any spot to a node; generated houses keep it, for their
// Matterport-like degree) 74.9-90.3 % of the 9 Sweet Home 3D example homes' free floor is
// within 1 m of a node; at 0.44 (0.99 m) 91.1-97.5 % is (`emnav audit`, docs/results/project-notebook.md "Real homes").
// Real homes' rooms are larger and more open than generated ones, so the same ratio leaves
// counters, corners and open-plan ends without a node an instruction could stop at.
//
// Why their body is narrower (radius 0.23 m, a 0.46 m capsule; generated houses keep 0.25 m):
// a door of nominal width 0.60 m (Sweet Home 3D's width, IfcDoor.OverallWidth: the frame
// included) with 4 cm jambs and its 4 cm leaf open against one leaves 0.48 m clear, which a
// person passes (0.46 m is the mean adult shoulder breadth); a 0.45 m gap must not pass. The
// clearance is exact contact (Bullet, 1 mm tolerance), so 2 cm of slack remain in such a
// door; tests/test_sim_doorways.cpp builds each case.
#pragma once

#include "sim/nav/graph_builder.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::sim {

// What `emnav import` writes into house.json as "graph_settings".
nlohmann::json importedHouseGraphSettings();

// Applies the "graph_settings" of the house.json beside `mesh` (when the mesh is a house
// folder's house.glb and the file has them) to cfg: any keys of GraphBuilderConfig's field list
// (graph_builder.h), "agent" for the body's. Returns the settings that changed as "key value"
// strings (empty when none). Unknown keys, wrong types and values out of range throw Error
// naming house.json; cfg is then unchanged. Flags a user gave are applied after it, so they win.
std::vector<std::string> applyHouseGraphSettings(const std::filesystem::path& mesh, GraphBuilderConfig& cfg);
// The settings of `after` that differ from `before`, as "key value" ("agent.radius 0.2").
std::vector<std::string> changedSettings(const GraphBuilderConfig& before, const GraphBuilderConfig& after);

}  // namespace emnav::sim
