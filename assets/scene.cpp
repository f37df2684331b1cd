#include "assets/scene.h"

#include <algorithm>
#include <cmath>

namespace emnav::assets {

bool Region::contains(const Vec2& p) const {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool Region::contains(const Vec3& p) const {
  // Half a metre of slack below the floor so that points on the floor surface count.
  return p.z() >= floor_z - 0.5f && p.z() <= floor_z + height + 0.05f && contains(Vec2(p.x(), p.y()));
}

float Region::area() const {
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
    a += double(polygon[j].x()) * polygon[i].y() - double(polygon[i].x()) * polygon[j].y();
  return float(std::abs(a) * 0.5);
}

Aabb Scene::bounds() const {
  Aabb b;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) b.extend(positions[t[k]]);
  return b;
}

Vec3 Scene::faceNormal(std::size_t tri) const {
  const auto& t = triangles[tri];
  Vec3 n = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
  const float len = n.norm();
  return len > 0.0f ? Vec3(n / len) : Vec3(0.0f, 0.0f, 1.0f);
}

int Scene::categoryOfTriangle(std::size_t tri) const {
  const int obj = triangle_object[tri];
  return obj > 0 ? objects[obj - 1].category : 0;
}

int Scene::categoryId(const std::string& name) const {
  auto it = std::find(categories.begin(), categories.end(), name);
  return it == categories.end() ? -1 : int(it - categories.begin());
}

int Scene::regionAt(const Vec3& p) const {
  for (const auto& r : regions)
    if (r.contains(p)) return r.id;
  return -1;
}

void assignRegions(Scene& scene) {
  scene.triangle_region.assign(scene.triangles.size(), -1);
  if (scene.regions.empty()) return;
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const auto& t = scene.triangles[i];
    Vec3 c = (scene.positions[t[0]] + scene.positions[t[1]] + scene.positions[t[2]]) / 3.0f;
    // Nudge along the normal's horizontal part so a wall's face belongs to the room it faces.
    Vec3 n = scene.faceNormal(i);
    Vec3 probe = c + Vec3(n.x(), n.y(), 0.0f) * 0.05f;
    int r = scene.regionAt(probe);
    if (r < 0) r = scene.regionAt(c);
    scene.triangle_region[i] = r;
  }
  for (auto& o : scene.objects)
    if (o.region < 0 && !o.bounds.empty()) {
      Vec3 c = o.bounds.center();
      c.z() = o.bounds.min.z() + 0.05f;
      o.region = scene.regionAt(c);
    }
}

void computeObjectBounds(Scene& scene) {
  for (auto& o : scene.objects) o.bounds = Aabb();
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const int obj = scene.triangle_object[i];
    if (obj <= 0) continue;
    for (int k = 0; k < 3; ++k) scene.objects[obj - 1].bounds.extend(scene.positions[scene.triangles[i][k]]);
  }
}

}  // namespace emnav::assets
