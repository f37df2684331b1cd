// The ray-tracing extras of a backend that can trace arbitrary rays (Embree; a rasteriser
// cannot): images of any rays, and equirectangular panoramas traced directly. A Renderer
// that has them returns itself from rayTracer(); for the others it is nullptr, and the free
// functions below throw emnav::Error naming the backend.
#pragma once

#include "render/renderer.h"

#include <vector>

namespace emnav::render {

// A width x height image of rays, row-major (ray i is pixel (i % width, i / width)); one
// shared origin when `origins` has one element. Neighbouring pixels should have similar
// directions (backends trace 4x4 pixel packets).
struct RayImage {
  int width = 0;
  int height = 0;
  std::vector<Vec3> origins;
  std::vector<Vec3> directions;
};

class RayTracer {
 public:
  virtual ~RayTracer() = default;
  // Traces and shades `rays` like a view (same light model and semantics). depth holds the
  // ray parameter t of the hit: the distance in metres for unit directions (an equirect's
  // range), the z-depth for directions with a unit forward component (a pinhole view).
  // Throws emnav::Error when the sizes of `rays` disagree.
  virtual void renderRays(const RayImage& rays, const RenderOptions& opt, Frame& out) const = 0;
  // An equirectangular panorama (2:1, e.g. 2048x1024) traced directly from rays; depth is
  // the range (distance from the camera centre), not a z-depth.
  virtual Frame renderEquirect(const Vec3& position, int width, int height, const RenderOptions& opt) const = 0;
};

// r.rayTracer(), or emnav::Error "WHAT: needs a ray-tracing backend, this renderer is 'osmesa'".
const RayTracer& requireRayTracer(const Renderer& r, const char* what);

inline void renderRays(const Renderer& r, const RayImage& rays, const RenderOptions& opt, Frame& out) {
  requireRayTracer(r, "renderRays").renderRays(rays, opt, out);
}
inline Frame renderEquirect(const Renderer& r, const Vec3& position, int width, int height,
                            const RenderOptions& opt = {}) {
  return requireRayTracer(r, "renderEquirect").renderEquirect(position, width, height, opt);
}

// The equirectangular direction of pixel centre (px, py) in a width x height panorama:
// the centre column looks along heading 0 (+y), heading grows to the right (clockwise seen
// from above, as MatterSim's), the top row looks straight up; unit length.
Vec3 equirectDirection(int width, int height, float px, float py);

}  // namespace emnav::render
