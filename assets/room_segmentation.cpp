#include "assets/room_segmentation.h"

#include "assets/furniture_categories.h"
#include "assets/plan_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

namespace emnav::assets {
namespace {

constexpr float kUpCos = 0.9063f;  // cos 25 degrees

// Floor levels: heights holding level_min_area of upward faces, the largest first, none
// within level_separation of a larger one.
std::vector<float> findLevels(const Scene& s, const RoomSegmentationConfig& cfg) {
  constexpr float kBin = 0.05f;
  std::map<long, std::pair<double, double>> bins;  // bin -> (area, area * z)
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tri = s.triangles[t];
    const Vec3 &a = s.positions[tri[0]], &b = s.positions[tri[1]], &c = s.positions[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    const float len = n.norm();
    if (!(len > 1e-12f) || n.z() < kUpCos * len) continue;
    const float z = (a.z() + b.z() + c.z()) / 3.0f;
    auto& bin = bins[long(std::floor(z / kBin))];
    bin.first += 0.5 * len;
    bin.second += 0.5 * len * z;
  }
  std::vector<std::pair<double, long>> by_area;
  for (const auto& [k, v] : bins) by_area.push_back({v.first, k});
  std::sort(by_area.rbegin(), by_area.rend());
  std::vector<float> levels;
  for (const auto& [area, k] : by_area) {
    if (area < cfg.level_min_area) break;
    double a = 0, az = 0;  // the bin and its neighbours: a floor a few mm off a bin edge
    for (long j = k - 1; j <= k + 1; ++j)
      if (auto it = bins.find(j); it != bins.end()) a += it->second.first, az += it->second.second;
    const float z = float(az / a);
    if (std::none_of(levels.begin(), levels.end(), [&](float l) { return std::abs(l - z) < cfg.level_separation; }))
      levels.push_back(z);
  }
  std::sort(levels.begin(), levels.end());
  return levels;
}

// The part of a triangle between heights lo and hi (Sutherland-Hodgman), as a plan polygon.
std::vector<Vec2> sliceBetween(const std::array<Vec3, 3>& tri, float lo, float hi) {
  std::vector<Vec3> poly(tri.begin(), tri.end()), next;
  auto clip = [&](float h, bool keep_above) {
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec3& p = poly[i];
      const Vec3& q = poly[(i + 1) % poly.size()];
      const bool pin = keep_above ? p.z() >= h : p.z() <= h;
      const bool qin = keep_above ? q.z() >= h : q.z() <= h;
      if (pin) next.push_back(p);
      if (pin != qin) next.push_back(p + (q - p) * ((h - p.z()) / (q.z() - p.z())));
    }
    poly.swap(next);
  };
  clip(lo, true);
  if (!poly.empty()) clip(hi, false);
  std::vector<Vec2> out;
  for (const Vec3& p : poly) out.emplace_back(p.x(), p.y());
  return out;
}

// Marks the plan of every triangle part between heights lo and hi: its area by cell centres,
// its edges by the cells they cross (a vertical wall's plan is a line).
// Which triangles a band takes: all (obstacles to walking), steep ones (within 30 degrees of
// vertical: walls, not a roof), the others (a roof or ceiling overhead; either way up, as
// exported windings are not to be trusted), or the sloped ones of 1 m² or more (a roof coming
// down, not a table, a duvet or a chair's back).
enum class Faces { kAll, kSteep, kOverhead, kSloped };

// Categories that are furniture (furniture_categories.h, and importers' generic "furniture"):
// a 2 m wardrobe's sides reach the wall band, but a wardrobe does not divide a room.
std::vector<char> furnitureCategories(const Scene& s) {
  std::vector<char> is(s.categories.size(), 0);
  for (std::size_t c = 0; c < s.categories.size(); ++c) {
    const auto& names = furnitureCategoryNames();
    is[c] = s.categories[c] == "furniture" || std::find(names.begin(), names.end(), s.categories[c]) != names.end();
  }
  return is;
}

void markBand(const Scene& s, const PlanGrid& g, float lo, float hi, Faces faces, std::vector<std::uint8_t>& mask) {
  const std::vector<char> furniture = faces != Faces::kAll ? furnitureCategories(s) : std::vector<char>();
  for (std::size_t k = 0; k < s.triangles.size(); ++k) {
    const auto& tri = s.triangles[k];
    if (!furniture.empty() && furniture[std::size_t(s.categoryOfTriangle(k))]) continue;
    const std::array<Vec3, 3> t = {s.positions[tri[0]], s.positions[tri[1]], s.positions[tri[2]]};
    const float zmin = std::min({t[0].z(), t[1].z(), t[2].z()}), zmax = std::max({t[0].z(), t[1].z(), t[2].z()});
    if (zmax < lo || zmin > hi) continue;
    if (faces != Faces::kAll) {
      const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
      const bool steep = std::abs(n.z()) <= 0.5f * n.norm(), level = std::abs(n.z()) >= 0.97f * n.norm();
      if (faces == Faces::kSteep ? !steep : steep) continue;
      if (faces == Faces::kSloped && (steep || level || n.norm() < 2.0f)) continue;  // under 1 m²: furniture
    }
    const std::vector<Vec2> p = sliceBetween(t, lo, hi);
    if (p.empty()) continue;
    fillPolygon(g, p, mask);
    for (std::size_t i = 0; i < p.size(); ++i) drawSegment(g, p[i], p[(i + 1) % p.size()], mask);
  }
}

// Doors and windows (categories "door" and "window") of the level at height z: each one's plan
// footprint (the convex hull of its vertices, so a frame's two jambs close the opening between
// them), unless it is wider than `max_width` (an arch, an opening rather than a door).
void markOpenings(const Scene& scene, const PlanGrid& g, float z, float max_width, std::vector<std::uint8_t>& mask) {
  const int door = scene.categoryId("door"), window = scene.categoryId("window");
  if (door < 0 && window < 0) return;
  std::map<int, std::vector<Vec2>> points;  // by object id
  for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
    const int c = scene.categoryOfTriangle(t);
    if (c < 0 || (c != door && c != window)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = scene.positions[std::size_t(scene.triangles[t][k])];
      // From the floor to a tall window's head (2.4 m), short of the next level's sills.
      if (v.z() > z - 0.3f && v.z() < z + 2.4f) points[scene.triangle_object[t]].emplace_back(v.x(), v.y());
    }
  }
  for (auto& [id, p] : points) {
    std::sort(p.begin(), p.end(),
              [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    if (p.size() < 3) continue;
    auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
      return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<Vec2> hull(2 * p.size());  // Andrew's monotone chain
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
      hull[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
      while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
      hull[k++] = p[i];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    if (hull.size() < 3) continue;
    float width = 0;  // the hull's diameter: a door's width (its depth is the wall's)
    for (const Vec2& a : hull)
      for (const Vec2& b : hull) width = std::max(width, (a - b).norm());
    if (width > max_width) continue;
    fillPolygon(g, hull, mask);
    for (std::size_t i = 0; i < hull.size(); ++i) drawSegment(g, hull[i], hull[(i + 1) % hull.size()], mask);
  }
}

// Squared Euclidean distance (in cells) to the nearest cell where `seed` is set (Felzenszwalb &
// Huttenlocher's lower envelope of parabolas, by columns then rows).
std::vector<float> distanceTransform(const PlanGrid& g, const std::vector<std::uint8_t>& seed) {
  constexpr double kInf = 1e20;
  std::vector<double> d(g.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = seed[i] ? 0.0 : kInf;
  const std::size_t longest = std::size_t(std::max(g.width, g.height));
  std::vector<double> f(longest), z(longest + 1);
  std::vector<int> v(longest);
  auto pass = [&](int n, auto at) {
    for (int q = 0; q < n; ++q) f[std::size_t(q)] = at(q);
    auto meet = [&](int q, int p) {  // where the parabolas rooted at q and p cross
      return ((f[std::size_t(q)] + double(q) * q) - (f[std::size_t(p)] + double(p) * p)) / (2.0 * (q - p));
    };
    int k = 0;
    v[0] = 0;
    z[0] = -kInf * kInf;
    z[1] = kInf * kInf;
    for (int q = 1; q < n; ++q) {
      double s = meet(q, v[std::size_t(k)]);
      while (s <= z[std::size_t(k)]) s = meet(q, v[std::size_t(--k)]);
      ++k;
      v[std::size_t(k)] = q;
      z[std::size_t(k)] = s;
      z[std::size_t(k) + 1] = kInf * kInf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z[std::size_t(k) + 1] < q) ++k;
      const int p = v[std::size_t(k)];
      at(q) = double(q - p) * (q - p) + f[std::size_t(p)];
    }
  };
  for (int x = 0; x < g.width; ++x) pass(g.height, [&](int y) -> double& { return d[g.index(x, y)]; });
  for (int y = 0; y < g.height; ++y) pass(g.width, [&](int x) -> double& { return d[g.index(x, y)]; });
  return std::vector<float>(d.begin(), d.end());
}

// Morphological opening of `mask` by a disc of `radius` metres: what no disc fits inside is cleared.
void openMask(const PlanGrid& g, std::vector<std::uint8_t>& mask, float radius) {
  const float r2 = (radius / g.cell) * (radius / g.cell);
  std::vector<std::uint8_t> outside(g.size()), core(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) outside[i] = !mask[i];
  const std::vector<float> to_outside = distanceTransform(g, outside);
  for (std::size_t i = 0; i < g.size(); ++i) core[i] = to_outside[i] > r2;
  const std::vector<float> to_core = distanceTransform(g, core);
  for (std::size_t i = 0; i < g.size(); ++i) mask[i] = to_core[i] <= r2;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n, -1) {}
  int find(int a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  }
};

constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};

// Breadth-first spread over 4-neighbours from the cells in `queue`: `take(from, to)` says
// whether cell `to` joins (and does what joining means).
template <typename Take>
void spread4(const PlanGrid& g, std::deque<std::size_t>& queue, Take take) {
  while (!queue.empty()) {
    const std::size_t c = queue.front();
    queue.pop_front();
    const int x = int(c % std::size_t(g.width)), y = int(c / std::size_t(g.width));
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (g.inside(nx, ny) && take(c, g.index(nx, ny))) queue.push_back(g.index(nx, ny));
    }
  }
}

// Step 4: labels (>= 0) per free cell, -1 elsewhere.
std::vector<int> floodSegments(const PlanGrid& g, const std::vector<std::uint8_t>& free, const std::vector<float>& d2,
                               const std::vector<std::uint8_t>& covered, const RoomSegmentationConfig& cfg) {
  std::vector<int> order;
  for (std::size_t i = 0; i < free.size(); ++i)
    if (free[i]) order.push_back(int(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) { return d2[std::size_t(a)] > d2[std::size_t(b)]; });
  UnionFind uf(g.size());
  std::vector<float> peak(g.size(), 0.0f);
  std::vector<int> area(g.size(), 0);
  const float core_cells = cfg.min_core_area / g.cellArea();
  auto apart = [&](int a, int b, float s) {
    return s <= cfg.door_half_width && peak[std::size_t(a)] - s >= cfg.min_prominence &&
           peak[std::size_t(b)] - s >= cfg.min_prominence && float(area[std::size_t(a)]) >= core_cells &&
           float(area[std::size_t(b)]) >= core_cells;
  };
  for (int c : order) {
    const int x = c % g.width, y = c / g.width;
    const float dist = std::sqrt(d2[std::size_t(c)]) * g.cell;
    std::vector<int> roots;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!g.inside(nx, ny) || uf.parent[g.index(nx, ny)] < 0) continue;
      const int r = uf.find(int(g.index(nx, ny)));
      // A basin is all covered or all open: the building ends where its cover does.
      if (covered[std::size_t(r)] != covered[std::size_t(c)]) continue;
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    if (roots.empty()) {
      uf.parent[std::size_t(c)] = c;
      peak[std::size_t(c)] = dist;
      area[std::size_t(c)] = 1;
      continue;
    }
    std::sort(roots.begin(), roots.end(), [&](int a, int b) { return peak[std::size_t(a)] > peak[std::size_t(b)]; });
    const int into = roots[0];
    for (std::size_t k = 1; k < roots.size(); ++k) {
      const int r = roots[k];
      if (apart(into, r, dist)) continue;
      uf.parent[std::size_t(r)] = into;
      area[std::size_t(into)] += area[std::size_t(r)];
    }
    uf.parent[std::size_t(c)] = into;
    ++area[std::size_t(into)];
  }
  std::vector<int> label(g.size(), -1);
  std::map<int, int> compact;
  for (int c : order) {
    const int r = uf.find(c);
    auto it = compact.emplace(r, int(compact.size())).first;
    label[std::size_t(c)] = it->second;
  }
  return label;
}

// The void connected to the grid's edge: around the building, not a stairwell or a gallery's
// opening inside it.
std::vector<std::uint8_t> outsideVoid(const PlanGrid& g, const std::vector<std::uint8_t>& floor,
                                      const std::vector<std::uint8_t>& blocked, const std::vector<std::uint8_t>& wall,
                                      const std::vector<std::uint8_t>& overhead) {
  std::vector<std::uint8_t> out(g.size(), 0);
  auto isVoid = [&](std::size_t i) { return !floor[i] && !blocked[i] && !wall[i] && !overhead[i]; };
  std::deque<std::size_t> queue;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if ((x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) && isVoid(g.index(x, y))) {
        out[g.index(x, y)] = 1;
        queue.push_back(g.index(x, y));
      }
  spread4(g, queue, [&](std::size_t, std::size_t i) {
    if (out[i] || !isVoid(i)) return false;
    out[i] = 1;
    return true;
  });
  return out;
}

// Step 5: joins small segments to their neighbours, drops open ones. Returns labels renumbered.
std::vector<int> cleanSegments(const PlanGrid& g, std::vector<int> label, const std::vector<std::uint8_t>& outside,
                               const std::vector<float>& d2, const RoomSegmentationConfig& cfg,
                               RoomSegmentationReport& rep) {
  int n = 0;
  for (int l : label) n = std::max(n, l + 1);
  const std::size_t count = static_cast<std::size_t>(n);
  std::vector<int> area(count, 0), to_void(count, 0), border(count, 0);
  std::vector<float> peak(count, 0.0f);  // the largest D (squared cells)
  std::map<std::pair<int, int>, int> shared;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int l = label[g.index(x, y)];
      if (l < 0) continue;
      ++area[std::size_t(l)];
      peak[std::size_t(l)] = std::max(peak[std::size_t(l)], d2[g.index(x, y)]);
      for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        const int m = g.inside(nx, ny) ? label[g.index(nx, ny)] : -1;
        if (m == l) continue;
        ++border[std::size_t(l)];
        if (m >= 0)
          ++shared[{l, m}];
        else if (!g.inside(nx, ny) || outside[g.index(nx, ny)])
          ++to_void[std::size_t(l)];
      }
    }
  // Small segments into the neighbour with the longest common border, smallest first.
  std::vector<int> into(static_cast<std::size_t>(n));
  std::iota(into.begin(), into.end(), 0);
  auto find = [&](int a) {
    while (into[std::size_t(a)] != a) a = into[std::size_t(a)];
    return a;
  };
  const float min_cells = cfg.min_room_area / g.cellArea();
  while (true) {
    int small = -1;
    for (int l = 0; l < n; ++l)
      if (find(l) == l && area[std::size_t(l)] > 0 && float(area[std::size_t(l)]) < min_cells &&
          (small < 0 || area[std::size_t(l)] < area[std::size_t(small)]))
        small = l;
    if (small < 0) break;
    std::map<int, int> nb;
    for (const auto& [ab, count] : shared)
      if (find(ab.first) == small && find(ab.second) != small) nb[find(ab.second)] += count;
    ++rep.small_merged;
    if (nb.empty()) {  // alone (a pocket inside a wall): dropped
      area[std::size_t(small)] = 0;
      into[std::size_t(small)] = small;
      continue;
    }
    const int best =
        std::max_element(nb.begin(), nb.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    into[std::size_t(small)] = best;
    area[std::size_t(best)] += area[std::size_t(small)];
    to_void[std::size_t(best)] += to_void[std::size_t(small)];
    border[std::size_t(best)] += border[std::size_t(small)];
    peak[std::size_t(best)] = std::max(peak[std::size_t(best)], peak[std::size_t(small)]);
  }
  // Open ground: the border (to other segments too, which a doorway joins) mostly on the void
  // around the building.
  // Dropped open ground counts as void for its neighbours, so the test repeats until nothing
  // more drops (a strip under the eaves between the walls and the open ground around them).
  std::vector<char> dropped(count, 0);
  for (int l = 0; l < n; ++l)
    if (find(l) == l && area[std::size_t(l)] > 0 &&
        std::sqrt(peak[std::size_t(l)]) * g.cell < 0.5f * cfg.min_room_width) {  // a wall's top, a ledge
      dropped[std::size_t(l)] = 1;
      ++rep.narrow_dropped;
    }
  for (bool again = true; again;) {
    again = false;
    std::vector<int> inner(count, 0), to_dropped(count, 0);
    for (const auto& [ab, c] : shared) {
      const int a = find(ab.first), b = find(ab.second);
      if (a == b)
        inner[std::size_t(a)] += c;  // border between parts merged into one: not border any more
      else if (dropped[std::size_t(b)] && !dropped[std::size_t(a)])
        to_dropped[std::size_t(a)] += c;
    }
    for (int l = 0; l < n; ++l) {
      if (find(l) != l || area[std::size_t(l)] == 0 || dropped[std::size_t(l)]) continue;
      const float b = float(border[std::size_t(l)] - inner[std::size_t(l)]);
      if (b > 0 && float(to_void[std::size_t(l)] + to_dropped[std::size_t(l)]) > cfg.max_open_border * b) {
        dropped[std::size_t(l)] = 1;
        ++rep.open_dropped;
        again = true;
      }
    }
  }
  std::vector<int> final_id(count, -1);
  int next = 0;
  for (int l = 0; l < n; ++l)
    if (find(l) == l && area[std::size_t(l)] > 0 && !dropped[std::size_t(l)]) final_id[std::size_t(l)] = next++;
  for (int& l : label)
    if (l >= 0) l = final_id[std::size_t(find(l))];
  return label;
}

// Step 6, first half: floor under a low roof (no headroom, no wall) goes to the nearest segment.
void restoreLowCeilings(const PlanGrid& g, std::vector<int>& label, const std::vector<std::uint8_t>& floor,
                        const std::vector<std::uint8_t>& overhead, const std::vector<std::uint8_t>& wall) {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0) queue.push_back(i);
  spread4(g, queue, [&](std::size_t from, std::size_t i) {
    if (label[i] >= 0 || !floor[i] || !overhead[i] || wall[i]) return false;
    label[i] = label[from];
    return true;
  });
}

}  // namespace

std::vector<Region> segmentRooms(const Scene& scene, const RoomSegmentationConfig& cfg,
                                 RoomSegmentationReport* report) {
  RoomSegmentationReport rep;
  rep.level_z = findLevels(scene, cfg);
  const float top = scene.bounds().max.z();
  struct Found {
    Region region;
    Vec2 centre;
  };
  std::vector<Found> found;
  for (std::size_t lv = 0; lv < rep.level_z.size(); ++lv) {
    const float z = rep.level_z[lv];
    // The level's floor triangles and their plan extent.
    std::vector<std::array<Vec3, 3>> floor_tris;
    Vec2 lo = Vec2::Constant(INFINITY), hi = Vec2::Constant(-INFINITY);
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      const auto& tri = scene.triangles[t];
      const std::array<Vec3, 3> p = {scene.positions[tri[0]], scene.positions[tri[1]], scene.positions[tri[2]]};
      const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
      const float len = n.norm();
      if (!(len > 1e-12f) || n.z() < kUpCos * len) continue;
      if (std::any_of(p.begin(), p.end(), [&](const Vec3& v) { return std::abs(v.z() - z) > cfg.floor_tolerance; }))
        continue;
      floor_tris.push_back(p);
      for (const Vec3& v : p) lo = lo.cwiseMin(Vec2(v.x(), v.y())), hi = hi.cwiseMax(Vec2(v.x(), v.y()));
    }
    if (floor_tris.empty()) continue;
    const float extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    const PlanGrid g = PlanGrid::covering(lo, hi, std::max(cfg.cell, extent / 4000.0f), 3);
    rep.cell = g.cell;
    std::vector<std::uint8_t> floor(g.size(), 0), blocked(g.size(), 0), wall(g.size(), 0), overhead(g.size(), 0),
        free(g.size(), 0);
    for (const auto& t : floor_tris)
      fillPolygon(g, {{t[0].x(), t[0].y()}, {t[1].x(), t[1].y()}, {t[2].x(), t[2].y()}}, floor);
    markBand(scene, g, z + cfg.walk_low, z + cfg.walk_high, Faces::kAll, blocked);
    markBand(scene, g, z + cfg.overhead_low, z + cfg.wall_high, Faces::kOverhead, overhead);
    markBand(scene, g, z + cfg.walk_low, z + cfg.overhead_low, Faces::kSloped, overhead);
    markBand(scene, g, z + cfg.wall_low, z + cfg.wall_high, Faces::kSteep, wall);
    if (cfg.doors_split) markOpenings(scene, g, z, cfg.max_door_width, wall);
    // Covered: a ceiling, a roof or the next level's floor somewhere above the walls' band.
    // Where covered floor meets uncovered floor (a garage door opening on its driveway, a
    // French window on a terrace) the building ends: the covered side's cell is a wall.
    std::vector<std::uint8_t> covered(g.size(), 0);
    markBand(scene, g, z + cfg.wall_high, z + cfg.cover_height, Faces::kOverhead, covered);
    openMask(g, covered, cfg.min_cover_width / 2);  // a lintel, a wall's top: no cover
    for (std::size_t i = 0; i < g.size(); ++i) free[i] = floor[i] && !wall[i] && !overhead[i];
    // D measures to whatever is not free and to the edge of the cover: the space under the
    // eaves between the walls and the open ground is as narrow as it looks.
    std::vector<std::uint8_t> edge(g.size(), 0);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const std::size_t i = g.index(x, y);
        edge[i] = !free[i];
        for (int k = 0; k < 4 && !edge[i]; ++k) {
          const int nx = x + kDx[k], ny = y + kDy[k];
          edge[i] = g.inside(nx, ny) && free[g.index(nx, ny)] && covered[g.index(nx, ny)] != covered[i];
        }
      }
    const std::vector<float> d2 = distanceTransform(g, edge);
    std::vector<int> label = cleanSegments(g, floodSegments(g, free, d2, covered, cfg),
                                           outsideVoid(g, floor, blocked, wall, overhead), d2, cfg, rep);
    restoreLowCeilings(g, label, floor, overhead, wall);
    int n = 0;
    for (int l : label) n = std::max(n, l + 1);
    const float next_z = lv + 1 < rep.level_z.size() ? rep.level_z[lv + 1] : top;
    for (int l = 0; l < n; ++l) {
      Region r;
      r.label = "unknown";
      r.level = int(lv);
      r.floor_z = z;
      r.height = std::max(2.0f, next_z - z);
      r.polygon = outlineOfCells(g, label, l, cfg.simplify);
      if (r.polygon.size() < 3) continue;
      Vec2 c = Vec2::Zero();
      for (const Vec2& p : r.polygon) c += p;
      c /= float(r.polygon.size());
      found.push_back({std::move(r), c});
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    if (a.region.level != b.region.level) return a.region.level < b.region.level;
    return a.centre.x() + a.centre.y() < b.centre.x() + b.centre.y();
  });
  // Levels that hold rooms, numbered from 0 (a ceiling's top can pass for a floor and hold none).
  std::map<int, int> level_index;
  for (const auto& f : found) level_index.emplace(f.region.level, 0);
  int next_level = 0;
  for (auto& [lv, index] : level_index) index = next_level++;
  std::vector<Region> out;
  for (auto& f : found) {
    f.region.level = level_index[f.region.level];
    f.region.id = int(out.size());
    f.region.name = "room_" + std::to_string(out.size() + 1);
    out.push_back(std::move(f.region));
  }
  if (report) *report = rep;
  return out;
}

}  // namespace emnav::assets
