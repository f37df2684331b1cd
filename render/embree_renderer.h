// Embree 3 ray-casting backend: one BVH per scene (SAH, built once), primary rays traced as
// 16-ray packets (rtcIntersect16, coherent) over 4x4 pixel tiles, 16x16-pixel blocks spread
// over a persistent pool of `threads` threads (0 = all cores). render() and renderViews() are
// const and thread-safe; concurrent callers share the pool (one runs parallel, the others
// in their own thread). renderViews() reuses the buffers of `out` when the sizes match, so
// pass the same vector again in loops (first touch of fresh memory is slow on small VMs).
//
// Besides the Renderer interface it can trace arbitrary rays, which a rasteriser cannot:
// renderRays() and renderEquirect() below. They take a Renderer made by makeEmbreeRenderer
// and throw emnav::Error for any other backend.
#pragma once

#include "render/renderer.h"

#include <memory>
#include <vector>

namespace emnav::render {

std::unique_ptr<Renderer> makeEmbreeRenderer(assets::ScenePtr scene, int threads = 0);

bool isEmbreeRenderer(const Renderer& r);

// A width x height image of rays, row-major (ray i is pixel (i % width, i / width)); one
// shared origin when `origins` has one element. Neighbouring pixels should have similar
// directions (rays are traced in 4x4 pixel packets).
struct RayImage {
  int width = 0;
  int height = 0;
  std::vector<Vec3> origins;
  std::vector<Vec3> directions;
};

// Traces and shades `rays` like a view (same light model and semantics). depth holds the ray
// parameter t of the hit: the distance in metres for unit directions (an equirect's range),
// the z-depth for directions with a unit forward component (a pinhole view).
void renderRays(const Renderer& r, const RayImage& rays, const RenderOptions& opt, Frame& out);

// The equirectangular direction of pixel centre (px, py) in a width x height panorama:
// the centre column looks along heading 0 (+y), heading grows to the right (clockwise seen
// from above, as MatterSim's), the top row looks straight up; unit length.
Vec3 equirectDirection(int width, int height, float px, float py);
// An equirectangular panorama (2:1, e.g. 2048x1024) traced directly from rays; depth is the
// range (distance from the camera centre), not a z-depth.
Frame renderEquirect(const Renderer& r, const Vec3& position, int width, int height, const RenderOptions& opt = {});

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
