// The classic generator (the first experiments' houses): a rectangular footprint split into
// rectangular rooms (an optional hallway strip, then a recursive area-weighted split), typed
// rooms, and doors between adjacent rooms forming a spanning tree plus a few loops. Two floors:
// the levels share the footprint and a hallway strip along x; the strip holds a walled
// stairwell cell (a "stairs" room of level 0 spanning both storeys) with the foot door on
// level 0 at one end and the top door on level 1 at the other; the strip's two other parts are
// hallways on each level. Always a valid plan, deterministic per rng.
#pragma once

#include "scenes/floor_plan.h"

namespace emnav::scenes {

// params.generator == "classic", params.floors 1 or 2 (layouts.h checks them).
FloorPlan generateClassicLayout(const FloorPlanParams& params, Rng& rng);

}  // namespace emnav::scenes
