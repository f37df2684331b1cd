// A generated house as data: the Scene (mesh, materials, procedural textures, objects, regions)
// plus the floor plan, the appearance style, the placed furniture with colour names and one
// camera view per room. house_generator.h makes and writes it; plan_image.h draws it.
#pragma once

#include "assets/scene.h"
#include "scenes/floor_plan.h"
#include "scenes/furniture.h"
#include "scenes/house_style.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace emnav::scenes {

class CatalogFurniture;

struct HouseParams {
  std::uint64_t seed = 1;
  FloorPlanParams plan;
  // Colour names from rendered views of each room (see house_generator.cpp); false keeps
  // the largest-surface names and skips the renders (layout-only tests).
  bool render_colors = true;
  // Furniture models people made (catalog_furniture.h) where one fits an item; null: every
  // item procedural (the houses before 2026-12-25).
  std::shared_ptr<const CatalogFurniture> catalog;
  std::string walls = "saturated";  // wall paints (house_style.h wallPaletteNames)
  std::string light = "flat";       // house_lighting.h lightNames: flat (the headlight) or homes (baked)
};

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
  std::vector<int> furniture_model;       // catalog model of furniture[i], -1: procedural
  std::vector<Window> windows;            // `light` homes: the windows made (house_lighting.h)
  std::vector<std::string> object_color;  // colour name per object (index id - 1)
  std::vector<RoomView> views;            // per room
  assets::Scene scene;
};

}  // namespace emnav::scenes
