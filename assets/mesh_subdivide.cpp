#include "assets/mesh_subdivide.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::assets {
namespace {

template <class T>
T lerp(const T& x, const T& y, float t) {
  return x + t * (y - x);
}
template <class T>
T mix(const std::vector<T>& a, const Eigen::Vector3i& v, float wa, float wb, float wc) {
  return wa * a[std::size_t(v[0])] + wb * a[std::size_t(v[1])] + wc * a[std::size_t(v[2])];
}

// Per-vertex attributes interpolated together.
struct Attributes {
  Scene& s;
  bool light;
  int add(int a, int b, float t) {  // a + t (b - a)
    const auto A = std::size_t(a), B = std::size_t(b);
    s.positions.push_back(lerp(s.positions[A], s.positions[B], t));
    s.normals.push_back(lerp(s.normals[A], s.normals[B], t).normalized());
    s.uvs.push_back(lerp(s.uvs[A], s.uvs[B], t));
    if (light) s.light.push_back(lerp(s.light[A], s.light[B], t));
    return int(s.positions.size()) - 1;
  }
  int add(const Eigen::Vector3i& v, float wa, float wb, float wc) {
    s.positions.push_back(mix(s.positions, v, wa, wb, wc));
    s.normals.push_back(mix(s.normals, v, wa, wb, wc).normalized());
    s.uvs.push_back(mix(s.uvs, v, wa, wb, wc));
    if (light) s.light.push_back(mix(s.light, v, wa, wb, wc));
    return int(s.positions.size()) - 1;
  }
};

}  // namespace

void subdivideTriangles(Scene& s, float max_edge, const std::vector<bool>& selected) {
  if (max_edge <= 0) return;
  Attributes attr{s, !s.light.empty()};
  const std::size_t n_tris = s.triangles.size();
  std::vector<Eigen::Vector3i> tris;
  std::vector<int> mat, obj, reg;
  tris.reserve(n_tris), mat.reserve(n_tris), obj.reserve(n_tris), reg.reserve(n_tris);
  auto emit = [&](const Eigen::Vector3i& t, std::size_t from) {
    tris.push_back(t);
    mat.push_back(s.triangle_material[from]);
    obj.push_back(s.triangle_object[from]);
    reg.push_back(s.triangle_region[from]);
  };
  for (std::size_t t = 0; t < n_tris; ++t) {
    const Eigen::Vector3i v = s.triangles[t];
    float longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (s.positions[std::size_t(v[k])] - s.positions[std::size_t(v[(k + 1) % 3])]).norm());
    if (t >= selected.size() || !selected[t] || !(longest > max_edge)) {
      emit(v, t);
      continue;
    }
    const int n = int(std::ceil(longest / max_edge));
    // Grid point (i, j): weight i/n on v1, j/n on v2, the rest on v0 (i + j <= n).
    std::map<std::pair<int, int>, int> grid;
    auto at = [&](int i, int j) {
      auto [it, fresh] = grid.emplace(std::make_pair(i, j), -1);
      if (!fresh) return it->second;
      const int k = n - i - j;
      if (i + j == 0) return it->second = v[0];
      if (i == n) return it->second = v[1];
      if (j == n) return it->second = v[2];
      // On an edge: `steps` of n from its end point a towards b, a the lower of the two by
      // position, so that the triangle on the edge's other side computes the same bits.
      int a = -1, b = -1, steps = 0;
      if (j == 0)
        a = v[0], b = v[1], steps = i;
      else if (i == 0)
        a = v[0], b = v[2], steps = j;
      else if (k == 0)
        a = v[1], b = v[2], steps = j;
      if (a >= 0) {
        const Vec3 &pa = s.positions[std::size_t(a)], &pb = s.positions[std::size_t(b)];
        if (std::lexicographical_compare(pb.data(), pb.data() + 3, pa.data(), pa.data() + 3))
          std::swap(a, b), steps = n - steps;
        return it->second = attr.add(a, b, float(steps) / float(n));
      }
      const float wb = float(i) / float(n), wc = float(j) / float(n);
      return it->second = attr.add(v, 1.0f - wb - wc, wb, wc);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        emit(Eigen::Vector3i(at(i, j), at(i + 1, j), at(i, j + 1)), t);
        if (i + j + 1 < n) emit(Eigen::Vector3i(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)), t);
      }
  }
  s.triangles = std::move(tris);
  s.triangle_material = std::move(mat);
  s.triangle_object = std::move(obj);
  s.triangle_region = std::move(reg);
}

}  // namespace emnav::assets
