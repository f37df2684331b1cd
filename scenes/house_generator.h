// A generated house: the Scene (mesh, materials, procedural textures, objects, regions) plus
// the floor plan, the appearance style, the placed furniture with colour names and one
// camera view per room. Deterministic: the same parameters give the same bytes on disk.
//
// Output folder (writeHouse):
//   house.glb                     the mesh (assets::saveScene, textures embedded)
//   house.glb.semantics.json      assets' sidecar + "color" per object (dominant colour name)
//   plan.png                      top-down plan: rooms coloured and labelled, doors, furniture
//   house.json                    seed, parameters, plan, style, furniture and room views
#pragma once

#include "assets/scene.h"
#include "scenes/floor_plan.h"
#include "scenes/furniture.h"
#include "scenes/house_style.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emnav::scenes {

struct HouseParams {
  std::uint64_t seed = 1;
  FloorPlanParams plan;
  // Colour names from rendered views of each room (see house_generator.cpp); false keeps
  // the largest-surface names and skips the renders (layout-only tests).
  bool render_colors = true;
};

// The seed of house `index` of a run seeded with `seed`: independent of how many houses
// the run makes.
std::uint64_t houseSeed(std::uint64_t seed, int index);

// A camera pose per room (MatterSim heading, clockwise from +y): at eye height on a free,
// reachable cell nearest the room centre, facing the longest free direction.
struct RoomView {
  assets::Vec3 position;
  float heading = 0.0f;
};

constexpr float kCameraHeight = 1.5f;

struct House {
  HouseParams params;
  FloorPlan plan;
  HouseStyle style;
  std::vector<Item> furniture;
  std::vector<int> furniture_object;      // object id of furniture[i]
  std::vector<std::string> object_color;  // colour name per object (index id - 1)
  std::vector<RoomView> views;            // per room
  assets::Scene scene;
};

House generateHouse(const HouseParams& params);

// assets::semanticsToJson plus "color" on every object.
nlohmann::json houseSemantics(const House& h);
// house.json: seed, parameters, plan, style and views.
nlohmann::json houseInfo(const House& h);
// Writes the folder atomically (replacing an existing one). `mesh` false skips house.glb
// and its sidecar (tests).
void writeHouse(const House& h, const std::filesystem::path& dir, bool mesh = true);

}  // namespace emnav::scenes
