// emnav-mesh-trial FILE: the trial read of assets/mesh_precheck.h in a process of its own. The
// caller forks and execs it, and judges by how it ends: exit 0 whatever assimp made of the
// file, a signal when assimp crashed on it, or still running past the caller's time limit.
// Its output goes nowhere (the caller points it at /dev/null).
#include "assets/importer.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    emnav::assets::trialReadMesh(argv[1]);
  } catch (...) {}
  return 0;
}
