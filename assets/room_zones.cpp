#include "assets/room_zones.h"

#include <set>

namespace emnav::assets {

namespace {

constexpr float kMinZoneArea = 4.0f;

// The part of `poly` where (p - o) . n >= 0 (Sutherland-Hodgman against one line; a concave
// outline may come back with zero-width bridges, which take no area).
std::vector<Vec2> clipHalfPlane(const std::vector<Vec2>& poly, const Vec2& o, const Vec2& n) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    const float da = (a - o).dot(n), db = (b - o).dot(n);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

float polygonArea(const std::vector<Vec2>& poly) {
  Region r;
  r.polygon = poly;
  return poly.size() < 3 ? 0.0f : r.area();
}

}  // namespace

int splitOpenPlan(Scene& scene, int region) {
  static const std::set<std::string> cooking = {"stove", "fridge", "sink", "dishwasher", "counter", "kitchen cabinet"};
  static const std::set<std::string> living = {"sofa", "tv", "armchair", "coffee table", "fireplace", "piano"};
  Vec2 kitchen = Vec2::Zero(), lounge = Vec2::Zero();
  int nk = 0, nl = 0;
  for (const Object& o : scene.objects) {
    if (o.region != region || o.bounds.empty()) continue;
    const std::string& c = scene.categories[std::size_t(o.category)];
    const Vec2 centre(o.bounds.center().x(), o.bounds.center().y());
    if (cooking.count(c)) kitchen += centre, ++nk;
    if (living.count(c)) lounge += centre, ++nl;
  }
  if (nk == 0 || nl == 0) return -1;
  kitchen /= float(nk), lounge /= float(nl);
  if ((kitchen - lounge).norm() < 0.5f) return -1;  // the two are mixed, not side by side
  const Vec2 mid = (kitchen + lounge) / 2, towards_kitchen = (kitchen - lounge).normalized();
  Region& r = scene.regions[std::size_t(region)];
  const std::vector<Vec2> k = clipHalfPlane(r.polygon, mid, towards_kitchen);
  const std::vector<Vec2> l = clipHalfPlane(r.polygon, mid, -towards_kitchen);
  if (polygonArea(k) < kMinZoneArea || polygonArea(l) < kMinZoneArea) return -1;
  Region zone = r;
  zone.id = int(scene.regions.size());
  zone.name = r.name + " kitchen";
  zone.label = "kitchen";
  zone.polygon = k;
  r.polygon = l;
  if (r.label == "unknown" || r.label.empty() || r.label == "kitchen") r.label = "living room";
  const int id = zone.id;
  scene.regions.push_back(std::move(zone));
  auto inKitchen = [&](const Vec3& p) { return (Vec2(p.x(), p.y()) - mid).dot(towards_kitchen) >= 0; };
  for (Object& o : scene.objects)
    if (o.region == region && !o.bounds.empty() && inKitchen(o.bounds.center())) o.region = id;
  for (std::size_t t = 0; t < scene.triangles.size(); ++t)
    if (scene.triangle_region[t] == region) {
      const auto& tri = scene.triangles[t];
      const Vec3 c = (scene.positions[tri[0]] + scene.positions[tri[1]] + scene.positions[tri[2]]) / 3.0f;
      if (inKitchen(c)) scene.triangle_region[t] = id;
    }
  return id;
}

}  // namespace emnav::assets
