// A direct glTF 2.0 writer (.glb with everything embedded, or .gltf + .bin + PNG files).
// emnav writes glTF itself rather than through assimp's glTF2 exporter, whose buffer grows
// by copying on every accessor: 2.7 s for a 50k-triangle, 400-object house against ~0.05 s
// here. The files read back through assimp like any other glTF.
#pragma once

#include "assets/scene.h"

#include <string>
#include <vector>

namespace emnav::assets {

// Geometry ready for writing, already in the file's axis convention.
struct ExportMesh {
  int material = 0;
  std::vector<float> positions;  // xyz per vertex
  std::vector<float> normals;    // xyz per vertex
  std::vector<float> uvs;        // uv per vertex, OpenGL convention (v up)
  std::vector<float> colors;     // rgb per vertex (COLOR_0: baked light), or none
  std::vector<std::uint32_t> indices;
};
struct ExportNode {
  std::string name;
  std::vector<int> meshes;  // indices into the mesh list
};
struct ExportMaterial {
  std::string name;
  Vec3 diffuse;
  int texture = -1;  // index into the PNG list
};

// Returns the files to write: (file name relative to the mesh's folder, bytes); the first is
// the mesh file itself. `binary` = GLB. `stem` names the side files of a .gltf.
std::vector<std::pair<std::string, std::string>> writeGltf(const std::string& file_name, const std::string& stem,
                                                           bool binary, const std::vector<ExportNode>& nodes,
                                                           const std::vector<ExportMesh>& meshes,
                                                           const std::vector<ExportMaterial>& materials,
                                                           const std::vector<std::string>& pngs);

}  // namespace emnav::assets
