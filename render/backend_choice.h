// The default rendering backend, "auto": whichever of Embree and OSMesa renders panoramas of
// the requested per-view size faster, from `emnav bench render` (~100k-triangle scene, RGB +
// depth + semantics, 2 vCPU). Measured 2026-12-13 (machine under load ~20, so +-30 % or
// worse), panoramas/s embree vs osmesa, 1 thread | 2 threads:
//   64x48 1.91 vs 0.27 | 2.82 vs 0.42     128x96  0.55 vs 0.22 | 0.99 vs 0.28
//   320x240 0.11 vs 0.09 | 0.21 vs 0.13   640x480 0.04 vs 0.05 | 0.07 vs 0.05
// OSMesa led only at 640x480 on 1 thread (1.3x, inside the noise) and trailed there on 2
// threads (the default on this machine), so "auto" is Embree at every measured size:
// kOsmesaFromPixels is where OSMesa would take over; re-measure before lowering it.
#pragma once

#include <limits>
#include <string>

namespace emnav::render {

constexpr long kOsmesaFromPixels = std::numeric_limits<long>::max();

// "auto" -> "embree" or "osmesa" for width x height views; any other name is returned as is
// (makeRenderer checks it).
std::string resolveBackend(const std::string& backend, int width, int height);

// One line for --help: what "auto" picks.
std::string autoBackendHelp();

}  // namespace emnav::render
