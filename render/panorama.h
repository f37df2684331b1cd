// R2R / MatterSim 36-view panoramas: viewIndex = 12 * elevationIndex + headingIndex,
// elevations -30, 0, +30 degrees (0-11 look down, 12-23 horizon, 24-35 up), headings
// 0, 30, ..., 330 degrees clockwise from +y.
#pragma once

#include "render/renderer.h"

#include <vector>

namespace emnav::render {

constexpr int kViews = 36;
constexpr int kHeadings = 12;
constexpr int kElevations = 3;
constexpr float kViewStep = float(M_PI) / 6.0f;  // 30 degrees

inline float viewHeading(int view) { return float(view % kHeadings) * kViewStep; }
inline float viewElevation(int view) { return float(view / kHeadings - 1) * kViewStep; }
inline int viewIndex(int elevation_index, int heading_index) { return kHeadings * elevation_index + heading_index; }
// The discrete view nearest a continuous heading/elevation (as MatterSim's viewIndex).
int nearestView(float heading, float elevation);

std::vector<CameraPose> panoramaPoses(const Vec3& camera_position);

struct Panorama {
  Intrinsics intrinsics;
  std::vector<Frame> views;  // 36, in viewIndex order
};

Panorama renderPanorama(const Renderer& r, const Vec3& camera_position, const Intrinsics& k,
                        const RenderOptions& opt = {});

}  // namespace emnav::render
