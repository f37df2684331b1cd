// What the renderer and the light baker both need from Embree: the scene's triangles as its
// geometry, and the floating-point mode its tracing threads want.
#pragma once

#include "assets/scene.h"

#include <embree3/rtcore.h>
#include <xmmintrin.h>

namespace emnav::render {

// Attaches all of `s`'s triangles to `rtc` as one triangle geometry (nothing for an empty
// scene); the caller commits the scene.
void attachTriangles(RTCDevice device, RTCScene rtc, const assets::Scene& s);

constexpr unsigned kMxcsrFtzDaz = 0x8040;  // flush-to-zero and denormals-are-zero

// FTZ/DAZ in the calling thread for the duration of a scope (Embree wants it; the thread's own
// floating-point mode is restored afterwards).
struct ScopedFtz {
  unsigned saved = _mm_getcsr();
  ScopedFtz() { _mm_setcsr(saved | kMxcsrFtzDaz); }
  ~ScopedFtz() { _mm_setcsr(saved); }
  ScopedFtz(const ScopedFtz&) = delete;
  ScopedFtz& operator=(const ScopedFtz&) = delete;
};

}  // namespace emnav::render
