// Whether a room is outdoors (a balcony, a terrace): from the building around it, since files
// name such rooms as they like or not at all. A room is outdoors when most of its floor has
// nothing overhead (no ceiling, slab or roof above head height) and, from its middle, at least
// 3 of 8 level sightlines leave the building without meeting a wall: an indoor room whose
// ceiling was left out (Sweet Home 3D draws rooms without one) still has walls all round, a
// terrace against the house has them on one side. Furniture does not count either way: a
// parasol is not a roof and a table is not a wall.
#pragma once

#include "assets/scene.h"

namespace emnav::assets {

bool isOutdoors(const Scene& scene, int region);

}  // namespace emnav::assets
