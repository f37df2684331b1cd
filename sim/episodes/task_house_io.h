// Loading the houses that tasks are generated on (`emnav gen-tasks --houses DIR`).
//
// DIR/houses.json lists the houses and their splits, in any of these shapes:
//   {"houses": [{"name": "house_0001", "split": "train", "dir": "house_0001"}, ...]}
//   [{"name": ..., "split": ...}, ...]
//   {"splits": {"train": ["house_0001", ...], "val_unseen": [...], "test": [...]}}
// ("scan" or "id" may stand for "name", "path" for "dir"; dir defaults to the name). Without
// houses.json every subfolder holding house.glb is a house, in name order, split 70/15/15
// into train / val_unseen / test. A house folder holds house.glb and its
// house.glb.semantics.json (object colours).
//
// Graphs: the first of  GRAPHS/<scan>_connectivity.json (when --graphs is given),
// DIR/<house>/<scan>_connectivity.json, DIR/graphs/<scan>_connectivity.json; when none
// exists the graph is built with sim/graph_builder.h (default parameters) - so gen-tasks
// works on the output of `emnav gen-houses` alone and uses `emnav graph` outputs when there.
#pragma once

#include "sim/episodes/task_house.h"
#include "sim/nav/connectivity.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace emnav::sim {

struct HouseRef {
  std::string scan, split;
  std::filesystem::path dir;
};

// Throws emnav::Error naming houses.json and the entry for malformed entries, or DIR when
// no house is found.
std::vector<HouseRef> listHouses(const std::filesystem::path& houses_dir);

// DIR/houses.json as it becomes with `added` in it: the existing index's houses that `keep`
// accepts and that `added` does not replace by name, then `added`; "splits" recomputed from
// the houses, the index's other keys kept. An index in another of the shapes above is
// rewritten in the {"houses": [...]} shape. Throws emnav::Error naming houses.json for a
// house with an unknown split. (`emnav import` keeps every house; `gen-houses` the imported.)
nlohmann::json mergeHousesIndex(const std::filesystem::path& dir, const std::vector<nlohmann::json>& added,
                                const std::function<bool(const nlohmann::json& house)>& keep);

struct LoadedHouse {
  TaskHouse house;
  GraphSidecar sidecar;
  bool built = false;  // graph built here (not read)
};

// Loads the scene, colours and graph (building it when missing) and computes visibility.
LoadedHouse loadTaskHouse(const HouseRef& ref, const std::filesystem::path& houses_dir,
                          const std::filesystem::path& graphs_dir, const VisibilityConfig& vis = {});

}  // namespace emnav::sim
