#include "render/panorama.h"

#include <cmath>

namespace emnav::render {

int nearestView(float heading, float elevation) {
  const float two_pi = 2.0f * float(M_PI);
  float h = std::fmod(heading, two_pi);
  if (h < 0) h += two_pi;
  int hi = int(std::lround(h / kViewStep)) % kHeadings;
  int ei = int(std::lround(elevation / kViewStep)) + 1;
  ei = ei < 0 ? 0 : (ei > 2 ? 2 : ei);
  return viewIndex(ei, hi);
}

std::vector<CameraPose> panoramaPoses(const Vec3& p) {
  std::vector<CameraPose> poses(kViews);
  for (int v = 0; v < kViews; ++v) poses[v] = CameraPose{p, viewHeading(v), viewElevation(v)};
  return poses;
}

Panorama renderPanorama(const Renderer& r, const Vec3& p, const Intrinsics& k, const RenderOptions& opt) {
  Panorama pano;
  pano.intrinsics = k;
  r.renderViews(panoramaPoses(p), k, opt, pano.views);
  return pano;
}

}  // namespace emnav::render
