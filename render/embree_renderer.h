// Embree 3 ray-casting backend: one BVH per scene (SAH, built once), primary rays traced as
// 16-ray packets (rtcIntersect16, coherent) over 4x4 pixel tiles, 16x16-pixel blocks spread
// over a persistent pool of `threads` threads (0 = all cores). render() and renderViews() are
// const and thread-safe; concurrent callers share the pool (one runs parallel, the others
// in their own thread). renderViews() reuses the buffers of `out` when the sizes match, so
// pass the same vector again in loops (first touch of fresh memory is slow on small VMs).
//
// It is also the RayTracer (ray_tracer.h): rayTracer() returns itself.
//
// Made by makeRenderer(scene, {"embree", threads}) (renderer.h); this header is for that
// factory and for the benchmark's raw ceiling below.
#pragma once

#include "render/renderer.h"

#include <memory>
#include <vector>

namespace emnav::render {

std::unique_ptr<Renderer> makeEmbreeRenderer(assets::ScenePtr scene, int threads = 0);

// For benchmarks: the bare Embree ceiling. trace() runs rtcIntersect16 over exactly the
// 16-ray packets that renderViews() traces for these poses, in the same 16x16-pixel work
// units, with no shading and no image writes. `store`: the packets are built once up front
// and only copied in the loop (48 bytes per ray: use for small sizes); otherwise each packet
// is generated in the loop by the renderer's own ray generator.
class RawTraceBench {
 public:
  RawTraceBench(const Renderer& r, const std::vector<CameraPose>& poses, const Intrinsics& k, int threads,
                bool store = true);
  ~RawTraceBench();
  std::size_t rays() const;
  // One pass over all packets on the bench's threads; returns the number of rays that hit.
  std::size_t trace() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emnav::render
