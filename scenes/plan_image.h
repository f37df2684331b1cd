// The top-down plan image of a house (one panel per floor, side by side): rooms filled with a
// colour per room type and labelled with their names, walls dark, door openings marked in
// red, furniture outlines, stair treads with the climbing direction, and the camera view of
// each room as an arrow.
#pragma once

#include "render/image.h"
#include "scenes/house.h"

namespace emnav::scenes {

render::ImageRGB drawPlan(const House& h, float pixels_per_metre = 48.0f);

}  // namespace emnav::scenes
