// Writes a Scene as a mesh file through assimp's exporter (GLB by default, textures
// embedded), one node per object named after it, plus the semantics sidecar. Atomic: the
// files appear complete or not at all.
#pragma once

#include "assets/scene.h"

#include <filesystem>

namespace emnav::assets {

// Format from the extension (.glb, .gltf, .obj, .ply). Writes `<path>.semantics.json` too
// when with_sidecar. Throws emnav::Error naming the file on failure.
void saveScene(const Scene& scene, const std::filesystem::path& path, bool with_sidecar = true);

}  // namespace emnav::assets
