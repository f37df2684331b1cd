// Writes a Scene as a mesh file through assimp's exporter (GLB by default, textures
// embedded), one node per object named after it, plus the semantics sidecar. Atomic: the
// files appear complete or not at all.
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <string>

namespace emnav::assets {

// Format from the extension (.glb, .gltf, .obj, .ply). Writes `<path>.semantics.json` too
// when with_sidecar. Throws emnav::Error naming the file on failure.
void saveScene(const Scene& scene, const std::filesystem::path& path, bool with_sidecar = true);

struct ExportOptions {
  // Axis convention of the written file: "auto" = the format's (y-up for glTF/GLB and OBJ,
  // z-up for PLY), so that loadScene with up="auto" recovers the scene; "y" or "z" force it.
  // The sidecar records the choice ("up"), and loadScene honours it when up="auto".
  std::string up = "auto";
  bool with_sidecar = true;
};
void saveScene(const Scene& scene, const std::filesystem::path& path, const ExportOptions& opt);

}  // namespace emnav::assets
