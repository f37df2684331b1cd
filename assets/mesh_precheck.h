// Checks made before a file reaches assimp, for malformed files that its readers (Debian's
// assimp 5.2, not instrumented and not emnav's to fix) do not reject but hang or crash on.
//   1. Structure checks for the faults found by fuzzing (tools/fuzz.sh mesh):
//      PLY without an `end_header` line: the ASCII reader seeks forever.
//      (A face index beyond the vertices crashed assimp's post-processing: the importer asks
//      assimp to validate the data structure first, importer.cpp.)
//   2. A trial read in a child process: the same read, its result thrown away, by the program
//      emnav-mesh-trial (tools/mesh_trial; found through $EMNAV_MESH_TRIAL or next to the
//      executable), or by the forked child itself where there is no such program. A child
//      that dies of a signal (an ai_assert abort in the triangulation on a malformed binary
//      PLY, a segfault) or outlives the time limit becomes emnav's error in the caller, which
//      then never hands the file to assimp itself. It costs a second parse (a generated
//      house's house.glb: milliseconds).
#pragma once

#include <filesystem>
#include <functional>

namespace emnav::assets {

// Throws emnav::Error("FILE: problem") for a file known to break assimp, or for which
// `trial_read` (the caller's assimp read; its return value is ignored) crashes or runs past
// `timeout_s` in a child process; returns otherwise.
void precheckMesh(const std::filesystem::path& path, const std::function<void()>& trial_read, double timeout_s);

}  // namespace emnav::assets
