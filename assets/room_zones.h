// Open plans as Matterport's regions have them: one zone per function. A room with both a
// kitchen's fixtures (stove, fridge, sink, dishwasher, kitchen cabinets, counter) and a living
// room's pieces (sofa, tv, armchair, coffee table, fireplace, piano) is cut in two along the
// perpendicular bisector of the two groups' centres: a kitchen zone and a living-room zone,
// each of at least 4 m² (else the room stays whole). The living zone keeps the room's region
// (its index, name and label, "living room" if the room had none of the two); the kitchen zone
// is a new region "<name> kitchen" at the end. Objects and triangles of the room go to the
// zone their centre is in.
#pragma once

#include "assets/scene.h"

namespace emnav::assets {

// Cuts scene.regions[region] as above; returns the new kitchen zone's index, or -1 when the
// room is not an open plan (or a zone would be too small).
int splitOpenPlan(Scene& scene, int region);

}  // namespace emnav::assets
