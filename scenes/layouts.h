// The floor-plan generators, by name: "classic" (classic_layout.h) and "homes" (home_layout.h).
#pragma once

#include "scenes/floor_plan.h"

#include <string>
#include <vector>

namespace emnav::scenes {

// The generators' names, for flags and house.json.
const std::vector<std::string>& floorPlanGenerators();

// Throws emnav::Error when the parameters are out of range (rooms outside 1..12, min > max,
// floors outside the generator's, an unknown generator). Always returns a valid plan for
// valid parameters.
FloorPlan generateFloorPlan(const FloorPlanParams& params, Rng& rng);

}  // namespace emnav::scenes
