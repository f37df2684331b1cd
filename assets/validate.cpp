#include "assets/validate.h"

#include "assets/core/error.h"

#include <cmath>
#include <sstream>

namespace emnav::assets {

float suggestScale(float size) {
  // A house is ~3-100 m across; of the usual wrong units, pick the one that brings the
  // scene closest to ~15 m (in log terms). Inches are left out: they would shadow cm.
  float best = 0.0f, best_d = 1e30f;
  for (float s : {0.01f, 0.001f, 1000.0f}) {
    const float m = size * s;
    const float d = std::abs(std::log(m / 15.0f));
    if (m >= 2.0f && m <= 200.0f && d < best_d) best = s, best_d = d;
  }
  return best;
}

namespace {
std::string fmt(float v) {
  std::ostringstream ss;
  ss.precision(v >= 100 ? 0 : 3);
  ss << std::fixed << v;
  return ss.str();
}
std::string scaleHint(float size) {
  const float s = suggestScale(size);
  if (s == 0.0f) return "check the model's units and pass --scale";
  const char* unit = s == 0.01f ? "centimetres" : s == 0.001f ? "millimetres" : "kilometres";
  std::ostringstream ss;
  ss << "looks like " << unit << "; pass --scale " << s;
  return ss.str();
}
}  // namespace

void validateScene(const Scene& scene, const std::string& file, std::vector<std::string>& warnings) {
  if (scene.triangles.empty()) throw Error(file, "no triangles (the file has no surface geometry)");
  for (std::size_t i = 0; i < scene.positions.size(); ++i) {
    const Vec3& p = scene.positions[i];
    if (!p.allFinite()) {
      std::ostringstream ss;
      ss << "vertex " << i << " is not finite (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
      throw Error(file, ss.str());
    }
  }
  const Aabb b = scene.bounds();
  const float size = b.size().maxCoeff();
  if (!(size <= kMaxSceneSize))
    throw Error(file, "scene is " + fmt(size) + " m across, larger than 10 km: " + scaleHint(size));
  if (size > kSuspectLarge)
    warnings.push_back(file + ": scene is " + fmt(size) +
                       " m across, too large for a house in metres: " + scaleHint(size));
  else if (size < kSuspectSmall)
    warnings.push_back(file + ": scene is only " + fmt(size) +
                       " m across, too small for a house in metres: " + scaleHint(size));
}

}  // namespace emnav::assets
