// Embree 3 ray-casting backend: one BVH per scene (SAH, built once), primary rays traced as
// 16-ray packets over 4x4 pixel tiles, tiles spread over `threads` threads. render() is
// const and thread-safe.
#pragma once

#include "render/renderer.h"

namespace emnav::render {

std::unique_ptr<Renderer> makeEmbreeRenderer(assets::ScenePtr scene, int threads = 0);

}  // namespace emnav::render
