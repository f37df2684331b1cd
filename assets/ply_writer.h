// A direct binary PLY writer: positions, normals, uvs and the material colour per vertex
// (PLY has no materials), faces in the order given. assimp's PLY exporter is not used: it
// pre-transforms the scene, which regroups faces by material and breaks the sidecar's
// triangle ranges, and assimp 5.2 crashes reading back the binary files it writes.
#pragma once

#include "assets/gltf_writer.h"

#include <string>
#include <vector>

namespace emnav::assets {

std::string writePly(const std::vector<ExportMesh>& meshes, const std::vector<ExportMaterial>& materials,
                     const std::string& comment);

}  // namespace emnav::assets
