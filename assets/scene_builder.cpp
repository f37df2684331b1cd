#include "assets/scene_builder.h"

#include <cmath>

namespace emnav::assets {

SceneBuilder::SceneBuilder() { scene_.categories.push_back("unknown"); }

int SceneBuilder::addTexture(Texture t) {
  scene_.textures.push_back(std::move(t));
  return int(scene_.textures.size()) - 1;
}

int SceneBuilder::addMaterial(const std::string& name, const Vec3& diffuse, int texture) {
  scene_.materials.push_back(Material{name, diffuse, texture});
  return int(scene_.materials.size()) - 1;
}

int SceneBuilder::category(const std::string& name) {
  int id = scene_.categoryId(name);
  if (id >= 0) return id;
  scene_.categories.push_back(name);
  return int(scene_.categories.size()) - 1;
}

int SceneBuilder::addObject(const std::string& name, const std::string& cat) {
  Object o;
  o.id = int(scene_.objects.size()) + 1;
  o.name = name;
  o.category = category(cat);
  scene_.objects.push_back(o);
  return o.id;
}

int SceneBuilder::addRegion(Region r) {
  r.id = int(scene_.regions.size());
  scene_.regions.push_back(std::move(r));
  return scene_.regions.back().id;
}

void SceneBuilder::triangle(const Vec3& a, const Vec3& b, const Vec3& c, int material, int object, const Vec2& ua,
                            const Vec2& ub, const Vec2& uc) {
  Vec3 n = (b - a).cross(c - a);
  const float len = n.norm();
  if (!(len > 1e-12f)) return;  // degenerate: contributes nothing visible
  n /= len;
  const int base = int(scene_.positions.size());
  scene_.positions.insert(scene_.positions.end(), {a, b, c});
  scene_.normals.insert(scene_.normals.end(), {n, n, n});
  scene_.uvs.insert(scene_.uvs.end(), {ua, ub, uc});
  scene_.triangles.emplace_back(base, base + 1, base + 2);
  scene_.triangle_material.push_back(material);
  scene_.triangle_object.push_back(object);
}

void SceneBuilder::quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int material, int object,
                        float uv_scale) {
  // uv: u along a->b, v along a->d, in metres / uv_scale.
  const Vec3 eu = b - a, ev = d - a;
  const float lu = eu.norm(), lv = ev.norm();
  auto uv = [&](const Vec3& p) {
    Vec3 r = p - a;
    return Vec2(lu > 0 ? r.dot(eu) / lu / uv_scale : 0.f, lv > 0 ? r.dot(ev) / lv / uv_scale : 0.f);
  };
  triangle(a, b, c, material, object, uv(a), uv(b), uv(c));
  triangle(a, c, d, material, object, uv(a), uv(c), uv(d));
}

void SceneBuilder::box(const Vec3& lo, const Vec3& hi, int material, int object, bool inward) {
  const Vec3 p[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  // Outward counter-clockwise faces.
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
  for (const auto& q : f) {
    if (inward)
      quad(p[q[3]], p[q[2]], p[q[1]], p[q[0]], material, object);
    else
      quad(p[q[0]], p[q[1]], p[q[2]], p[q[3]], material, object);
  }
}

void SceneBuilder::cylinder(const Vec3& c, float r, float h, int material, int object, int segments, float r_top) {
  if (r_top < 0) r_top = r;
  const Vec3 top = c + Vec3(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2.0f * float(M_PI) * i / segments, a1 = 2.0f * float(M_PI) * (i + 1) / segments;
    const Vec3 d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    quad(c + d0 * r, c + d1 * r, top + d1 * r_top, top + d0 * r_top, material, object);
    triangle(c, c + d1 * r, c + d0 * r, material, object);
    if (r_top > 0) triangle(top, top + d0 * r_top, top + d1 * r_top, material, object);
  }
}

void SceneBuilder::append(const Scene& o) {
  const int vbase = int(scene_.positions.size());
  const int mbase = int(scene_.materials.size());
  const int tbase = int(scene_.textures.size());
  const int obase = int(scene_.objects.size());
  const int rbase = int(scene_.regions.size());
  scene_.positions.insert(scene_.positions.end(), o.positions.begin(), o.positions.end());
  scene_.normals.insert(scene_.normals.end(), o.normals.begin(), o.normals.end());
  scene_.uvs.insert(scene_.uvs.end(), o.uvs.begin(), o.uvs.end());
  for (auto t : o.textures) scene_.textures.push_back(std::move(t));
  for (auto m : o.materials) {
    if (m.texture >= 0) m.texture += tbase;
    scene_.materials.push_back(std::move(m));
  }
  for (auto ob : o.objects) {
    ob.id += obase;
    ob.category = category(o.categories.at(std::size_t(ob.category)));
    if (ob.region >= 0) ob.region += rbase;
    scene_.objects.push_back(std::move(ob));
  }
  for (auto r : o.regions) {
    r.id += rbase;
    scene_.regions.push_back(std::move(r));
  }
  for (std::size_t i = 0; i < o.triangles.size(); ++i) {
    scene_.triangles.push_back(o.triangles[i] + Eigen::Vector3i::Constant(vbase));
    scene_.triangle_material.push_back(o.triangle_material[i] + mbase);
    scene_.triangle_object.push_back(o.triangle_object[i] > 0 ? o.triangle_object[i] + obase : 0);
  }
}

void SceneBuilder::appendInstance(const Scene& o, const Eigen::Affine3f& T, int object, int material) {
  const int vbase = int(scene_.positions.size());
  const int mbase = int(scene_.materials.size());
  const int tbase = int(scene_.textures.size());
  const Eigen::Matrix3f N = T.linear().inverse().transpose();
  const bool mirrored = T.linear().determinant() < 0;
  for (std::size_t i = 0; i < o.positions.size(); ++i) {
    scene_.positions.push_back(T * o.positions[i]);
    const Vec3 n = N * (i < o.normals.size() ? o.normals[i] : Vec3::UnitZ());
    scene_.normals.push_back(n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ());
  }
  scene_.uvs.insert(scene_.uvs.end(), o.uvs.begin(), o.uvs.end());
  scene_.uvs.resize(scene_.positions.size(), Vec2(0, 0));
  if (material < 0) {
    for (auto t : o.textures) scene_.textures.push_back(std::move(t));
    for (auto m : o.materials) {
      if (m.texture >= 0) m.texture += tbase;
      scene_.materials.push_back(std::move(m));
    }
  }
  for (std::size_t i = 0; i < o.triangles.size(); ++i) {
    Eigen::Vector3i t = o.triangles[i] + Eigen::Vector3i::Constant(vbase);
    if (mirrored) std::swap(t[1], t[2]);
    scene_.triangles.push_back(t);
    scene_.triangle_material.push_back(material >= 0 ? material : o.triangle_material[i] + mbase);
    scene_.triangle_object.push_back(object);
  }
}

Scene SceneBuilder::build() {
  Scene s = std::move(scene_);
  scene_ = Scene();
  scene_.categories.push_back("unknown");
  if (s.materials.empty()) s.materials.push_back(Material{"default", Vec3(0.8f, 0.8f, 0.8f), -1});
  computeObjectBounds(s);
  assignRegions(s);
  return s;
}

}  // namespace emnav::assets
