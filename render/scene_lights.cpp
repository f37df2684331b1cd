#include "render/scene_lights.h"

#include "assets/room_types.h"

#include <algorithm>
#include <string>

namespace emnav::render {
namespace {

// The area-weighted centre of a polygon (its first vertex for a degenerate one).
assets::Vec2 centroid(const std::vector<assets::Vec2>& p) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const assets::Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    const double c = double(u.x()) * v.y() - double(v.x()) * u.y();
    a += c, cx += (u.x() + v.x()) * c, cy += (u.y() + v.y()) * c;
  }
  if (std::abs(a) < 1e-9) return p.empty() ? assets::Vec2(0, 0) : p[0];
  return assets::Vec2(float(cx / (3 * a)), float(cy / (3 * a)));
}

}  // namespace

LightRig sceneLights(const assets::Scene& s) {
  LightRig rig;
  rig.ambient = Vec3::Constant(0.55f);
  const int window = s.categoryId("window");
  for (const assets::Object& o : s.objects) {
    if (window < 0 || o.category != window || o.bounds.empty()) continue;
    const Vec3 size = o.bounds.size(), c = o.bounds.center();
    const int thin = size.x() < size.y() ? 0 : 1;  // the wall's normal axis
    Vec3 axis = Vec3::Zero();
    axis[thin] = 1;
    const bool plus = s.regionAt(c + 0.4f * axis) >= 0, minus = s.regionAt(c - 0.4f * axis) >= 0;
    if (plus && minus) continue;
    WindowLight w;
    w.origin = o.bounds.min;
    w.origin[thin] = c[thin];
    w.u = Vec3::Zero(), w.u[1 - thin] = size[1 - thin];
    w.v = Vec3(0, 0, size.z());
    w.radiance = Vec3(0.9f, 0.95f, 1.0f);
    for (int dir : {1, -1}) {
      if ((dir > 0 && !plus && minus) || (dir < 0 && !minus && plus)) continue;
      w.normal = float(dir) * axis;
      rig.windows.push_back(w);
    }
    rig.emissive_objects.push_back({o.id, Vec3(0.85f, 0.9f, 0.95f)});
  }
  for (const assets::Region& r : s.regions) {
    const assets::RoomType* type = assets::roomTypeOfLabel(r.label);
    if (r.polygon.size() < 3 || r.area() < 2.0f || (type && type->outdoor)) continue;
    const assets::Vec2 c = centroid(r.polygon);
    LampLight L;
    L.position = Vec3(c.x(), c.y(), r.floor_z + r.height - 0.25f);
    L.color = Vec3(1.0f, 0.9f, 0.78f);
    L.power = 2.5f;
    rig.lamps.push_back(L);
  }
  return rig;
}

}  // namespace emnav::render
