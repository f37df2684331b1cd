// Generating a house (scenes/house.h): deterministic, the same parameters give the same bytes
// on disk.
//
// Output folder (writeHouse):
//   house.glb                     the mesh (assets::saveScene, textures embedded)
//   house.glb.semantics.json      assets' sidecar + "color" per object (dominant colour name)
//   plan.png                      top-down plan: rooms coloured and labelled, doors, furniture
//   house.json                    seed, parameters, plan, style, furniture and room views
#pragma once

#include "scenes/house.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emnav::scenes {

// The seed of house `index` of a run seeded with `seed`: independent of how many houses
// the run makes.
std::uint64_t houseSeed(std::uint64_t seed, int index);
// The seed of house `index` of split `split` ("train", "val_unseen", "test"): independent of how
// many houses any split has, so that asking for more houses of a split only adds houses to it
// and never moves or changes one (`emnav gen-houses`).
std::uint64_t houseSeed(std::uint64_t seed, const std::string& split, int index);

House generateHouse(const HouseParams& params);

// assets::semanticsToJson plus "color" on every object.
nlohmann::json houseSemantics(const House& h);
// house.json: seed, parameters, plan, style and views.
nlohmann::json houseInfo(const House& h);
// Writes the folder atomically (replacing an existing one). `mesh` false skips house.glb
// and its sidecar (tests).
void writeHouse(const House& h, const std::filesystem::path& dir, bool mesh = true);

}  // namespace emnav::scenes
