#include "render/ray_tracer.h"

#include "assets/core/error.h"

#include <cmath>

namespace emnav::render {

const RayTracer& requireRayTracer(const Renderer& r, const char* what) {
  if (const RayTracer* t = r.rayTracer()) return *t;
  throw Error(what, "needs a ray-tracing backend (embree), this renderer is '" + r.name() + "'");
}

Vec3 equirectDirection(int width, int height, float px, float py) {
  const float heading = (px / float(width) - 0.5f) * 2.0f * float(M_PI);
  const float elevation = (0.5f - py / float(height)) * float(M_PI);
  const float ce = std::cos(elevation);
  return Vec3(std::sin(heading) * ce, std::cos(heading) * ce, std::sin(elevation));
}

}  // namespace emnav::render
