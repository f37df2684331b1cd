// Floor plans laid out like real homes (the "homes" generator; floor_plan.h's classic one is a
// rectangle cut by a straight hallway). A storey is:
//   - a footprint of one to three blocks: a rectangle, or an L, T or U (wings on one side of the
//     main block);
//   - a day zone in the main block: living room, kitchen, dining room (an open plan in about
//     half the houses: one space without walls, each function its own region, as Matterport's
//     regions split an open plan), an entryway, a toilet, a laundry;
//   - a night zone of bedrooms, bathrooms and an office off a corridor that turns: along the
//     main block and into each wing (L, T, U), or an L inside the night half of a rectangle;
//   - rooms reached through rooms: an en-suite bathroom and a walk-in closet behind their
//     bedroom, rooms chained off the day zone by the door tree;
//   - a terrace on the living room (ground floor) and balconies on bedrooms above, walkable,
//     railed, of their own region labels;
//   - one to three storeys over the same corridors, joined by a stair in a well beside a
//     corridor: straight, U, L, winder or spiral (U and spiral stack for three storeys), each
//     with its foot and its arrival open to the corridor (where the opening above is wider
//     than the arrival, a balustrade guards the rest: house_generator.cpp); risers and goings
//     inside assets/stair_rules.h.
// The door tree, room sizes and the split of a rectangle into rooms are the classic
// generator's (plan_parts.h). Deterministic per rng.
#pragma once

#include "scenes/floor_plan.h"

namespace emnav::scenes {

// params.generator == "homes"; throws emnav::Error for floors outside 0..3.
FloorPlan generateHomeLayout(const FloorPlanParams& params, Rng& rng);

}  // namespace emnav::scenes
