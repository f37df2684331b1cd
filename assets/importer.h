// Loads any mesh format assimp reads (OBJ+MTL, glTF/GLB, PLY, FBX, DAE, 3DS, IFC, ...) into a
// Scene in emnav's frame (z up, metres), with textures (stb_image), and the semantics
// sidecar `<mesh>.semantics.json` when present (see semantics.h). Without a sidecar,
// object instances and categories come from the node hierarchy's names.
//
// Axes, decided per format from what assimp hands back: glTF/GLB (y-up by the spec), OBJ,
// FBX without axis metadata, X, LWO, AC3D and everything else are y-up and rotated
// (x, y, z) -> (x, -z, y); assimp itself already turns IFC, 3DS and COLLADA into y-up, so
// they take the same path. PLY, STL, Blender, 3MF and AMF stay z-up. FBX files carry their
// axis system (UpAxis/FrontAxis/CoordAxis + signs) and it is honoured. `up` overrides all.
// Units: FBX's UnitScaleFactor (centimetres per unit) is applied; assimp already converts
// IFC and COLLADA (<unit meter=...>) to metres and glTF is metres by the spec; OBJ, PLY, STL
// have no unit field, so suspicious sizes only warn (with the --scale to pass).
// Objects: one per node with meshes, named after the node; nodes with generic names
// ("Mesh.003", IfcMappedItem, ...) join their nearest meaningfully named ancestor. The
// traversal is depth-first, meshes in node order: this is the triangle order that the
// sidecar's triangle ranges refer to.
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::assets {

struct ImportOptions {
  std::string up = "auto";   // "auto" (from the format: glTF/OBJ/IFC... are y-up), "y" or "z"
  float scale = 1.0f;        // multiplies positions after the axis change (e.g. 0.01 for cm)
  bool load_sidecar = true;  // read <mesh>.semantics.json if it exists
  bool log_warnings = true;  // also log warnings with spdlog (off when the caller reports them)
  // The trial read in a child process (mesh_precheck.h) may take this long; a file that takes
  // longer is an error (assimp hangs on some corrupt files). The FZK-Haus reads in ~2 s.
  double assimp_timeout_s = 300.0;
};

// Throws emnav::Error("FILE: problem") for a missing, unreadable or corrupt file, no
// triangles, NaN/infinite vertices, or a scene larger than 10 km. Non-fatal problems (a
// texture that cannot be read, suspected wrong units) are returned in `warnings` and
// logged with spdlog.
// The assimp read loadScene makes, its result thrown away: the trial of mesh_precheck.h, run in
// a child process (emnav-mesh-trial).
void trialReadMesh(const std::filesystem::path& path);

Scene loadScene(const std::filesystem::path& path, const ImportOptions& opt = {},
                std::vector<std::string>* warnings = nullptr);

}  // namespace emnav::assets
