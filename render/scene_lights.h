// The light a scene that was not generated here (an imported home) gets for baking: daylight
// through each of its windows (objects of category "window") into the room beside it, and a
// lamp under the middle of each room's ceiling; window objects glow as panes do.
#pragma once

#include "render/light_bake.h"

namespace emnav::render {

// A window's light shines to the side of its thinnest axis where a room is (both sides when
// neither is, none when both are: glass between two rooms). Rooms under 2 m² and outdoor rooms
// (the room-type table's: terraces, balconies, gardens, roofs) get no lamp.
LightRig sceneLights(const assets::Scene& scene);

}  // namespace emnav::render
