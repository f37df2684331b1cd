// Stairs in meshes that name none, by their geometry alone (assets/stair_rules.h): level tread
// patches, each rising 0.13-0.22 m above the one before at 0.22-0.35 m of going (its riser edge
// touching the last one's), in a run that climbs from one floor to another at least 1.5 m higher
// (the start and end are floors of 4 m2 or more). Straight, L, U (a landing is a large tread),
// winder and spiral stairs are such runs; stepped shelving is not: it reaches no floor above.
// The graph builder gives the stair rule (physics_world.h) to the triangles found.
#pragma once

#include "assets/scene.h"

#include <vector>

namespace emnav::sim {

// Per triangle of the scene: the top of a tread of a stair found by geometry.
std::vector<bool> detectStairTreads(const assets::Scene& scene);

// The drawn riser of the scene's schematic stairs (assets/stair_rules.h, kStairDrawnRiseMax):
// per object of category "stairs", its riser is the most common rise (to 1 cm) between the
// heights of its treads (level faces of 0.05 m2 or more), seen at least 3 times; the largest
// such riser above kStairRiseMax and at most kStairDrawnRiseMax. 0 when no stair is drawn so.
float schematicStairRise(const assets::Scene& scene);

}  // namespace emnav::sim
