// Pinhole cameras with the MatterSim conventions: heading clockwise from +y towards +x,
// elevation positive up, both in radians; vertical field of view; square pixels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace emnav::render {

using Vec3 = Eigen::Vector3f;

struct CameraPose {
  Vec3 position = Vec3::Zero();
  float heading = 0.0f;    // radians, 0 = +y, pi/2 = +x
  float elevation = 0.0f;  // radians, positive looks up
};

struct Intrinsics {
  int width = 640;
  int height = 480;
  float vfov = float(M_PI) / 3.0f;  // 60 degrees
};

// The camera's orthonormal frame in world axes (right-handed, z up):
// right is horizontal, up = right x forward.
struct CameraFrame {
  Vec3 forward, right, up;
  static CameraFrame of(float heading, float elevation) {
    const float ch = std::cos(heading), sh = std::sin(heading);
    const float ce = std::cos(elevation), se = std::sin(elevation);
    CameraFrame f;
    f.forward = Vec3(sh * ce, ch * ce, se);
    f.right = Vec3(ch, -sh, 0.0f);
    f.up = f.right.cross(f.forward);
    return f;
  }
};

// The ray through pixel (px, py) (pixel centres at +0.5, row 0 at the top). Its forward
// component is exactly 1, so the hit distance t along it *is* the z-depth (MatterSim's depth).
inline Vec3 pixelRay(const CameraFrame& f, const Intrinsics& k, float px, float py) {
  const float ty = std::tan(k.vfov * 0.5f);
  const float tx = ty * float(k.width) / float(k.height);
  const float sx = (2.0f * px / float(k.width) - 1.0f) * tx;
  const float sy = (1.0f - 2.0f * py / float(k.height)) * ty;
  return f.forward + sx * f.right + sy * f.up;
}

// Projects a world point to pixel coordinates; returns false when behind the camera.
inline bool projectPoint(const CameraPose& pose, const Intrinsics& k, const Vec3& p, float& px, float& py,
                         float* depth = nullptr) {
  const CameraFrame f = CameraFrame::of(pose.heading, pose.elevation);
  const Vec3 d = p - pose.position;
  const float z = d.dot(f.forward);
  if (z <= 1e-6f) return false;
  const float ty = std::tan(k.vfov * 0.5f);
  const float tx = ty * float(k.width) / float(k.height);
  px = (d.dot(f.right) / z / tx + 1.0f) * 0.5f * float(k.width);
  py = (1.0f - d.dot(f.up) / z / ty) * 0.5f * float(k.height);
  if (depth) *depth = z;
  return true;
}

}  // namespace emnav::render
