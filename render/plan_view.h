// A plan image of any scene: an orthographic top-down view traced straight down from a cut
// height (rays start at `cut_z`, so the ceiling and the storeys above are cut away), with the
// region outlines and labels drawn over it. Needs a ray-tracing backend (ray_tracer.h); used
// for the plan.png of imported houses, where there is no generator plan to draw.
#pragma once

#include "render/canvas.h"
#include "render/renderer.h"

namespace emnav::render {

// Pixels whose ray hits nothing (or nothing within `max_depth` below the cut: the storeys
// below an upper storey's plan) are white. Region outlines are drawn for regions whose floor
// lies within 2 m below the cut.
ImageRGB renderPlanView(const Renderer& r, const MapTransform& T, float cut_z, float max_depth = 1e30f);

}  // namespace emnav::render
