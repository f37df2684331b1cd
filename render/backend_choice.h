// The default rendering backend, "auto": whichever of Embree and OSMesa renders panoramas
// of the requested per-view size faster, as measured by `emnav bench render` (~100k-triangle
// scene, 2 vCPU, RGB + depth + semantics): Embree below kOsmesaFromPixels per view, OSMesa
// (llvmpipe rasterisation) from there up, where ray casting's per-pixel cost dominates.
#pragma once

#include <string>

namespace emnav::render {

constexpr long kOsmesaFromPixels = 640L * 480L;

// "auto" -> "embree" or "osmesa" for width x height views; any other name is returned as is
// (makeRenderer checks it).
std::string resolveBackend(const std::string& backend, int width, int height);

// One line for --help: what "auto" picks.
std::string autoBackendHelp();

}  // namespace emnav::render
