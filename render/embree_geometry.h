// The scene's triangles as Embree geometry, for the renderer and the light baker alike.
#pragma once

#include "assets/scene.h"

#include <embree3/rtcore.h>

namespace emnav::render {

// Attaches all of `s`'s triangles to `rtc` as one triangle geometry (nothing for an empty
// scene); the caller commits the scene.
void attachTriangles(RTCDevice device, RTCScene rtc, const assets::Scene& s);

}  // namespace emnav::render
