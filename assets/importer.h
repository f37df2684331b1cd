// Loads any mesh format assimp reads (OBJ+MTL, glTF/GLB, PLY, FBX, DAE, 3DS, IFC, ...) into a
// Scene in emnav's frame (z up, metres), with textures (stb_image), and the semantics
// sidecar `<mesh>.semantics.json` when present (see semantics.h). Without a sidecar,
// object instances and categories come from the node hierarchy's names.
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::assets {

struct ImportOptions {
  std::string up = "auto";  // "auto" (from the format: glTF/OBJ/IFC... are y-up), "y" or "z"
  float scale = 1.0f;       // multiplies positions after the axis change (e.g. 0.01 for cm)
  bool load_sidecar = true; // read <mesh>.semantics.json if it exists
};

// Throws emnav::Error("FILE: problem") for a missing, unreadable or corrupt file, no
// triangles, NaN/infinite vertices, or a scene larger than 10 km. Non-fatal problems (a
// texture that cannot be read, suspected wrong units) are returned in `warnings` and
// logged with spdlog.
Scene loadScene(const std::filesystem::path& path, const ImportOptions& opt = {},
                std::vector<std::string>* warnings = nullptr);

}  // namespace emnav::assets
