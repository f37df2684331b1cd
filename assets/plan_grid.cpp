#include "assets/plan_grid.h"

#include "assets/polygon_tess.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace emnav::assets {

PlanGrid PlanGrid::covering(const Vec2& lo, const Vec2& hi, float cell, int margin) {
  PlanGrid g;
  g.cell = cell;
  g.origin = lo - Vec2::Constant(float(margin) * cell);
  g.width = int(std::ceil((hi.x() - lo.x()) / cell)) + 2 * margin;
  g.height = int(std::ceil((hi.y() - lo.y()) / cell)) + 2 * margin;
  g.width = std::max(g.width, 1);
  g.height = std::max(g.height, 1);
  return g;
}

void fillPolygon(const PlanGrid& g, const std::vector<Vec2>& polygon, std::vector<std::uint8_t>& mask,
                 std::uint8_t value) {
  const std::size_t n = polygon.size();
  if (n < 3) return;
  float ylo = polygon[0].y(), yhi = ylo;
  for (const Vec2& p : polygon) ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
  const int y0 = std::max(0, int(std::floor((ylo - g.origin.y()) / g.cell - 0.5f)));
  const int y1 = std::min(g.height - 1, int(std::ceil((yhi - g.origin.y()) / g.cell - 0.5f)));
  std::vector<float> xs;
  for (int y = y0; y <= y1; ++y) {
    const float cy = g.origin.y() + (float(y) + 0.5f) * g.cell;
    xs.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[j];
      if ((a.y() > cy) != (b.y() > cy)) xs.push_back(a.x() + (cy - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x is in [xs[k], xs[k+1]).
      const int xa = std::max(0, int(std::ceil((xs[k] - g.origin.x()) / g.cell - 0.5f)));
      const int xb = std::min(g.width - 1, int(std::ceil((xs[k + 1] - g.origin.x()) / g.cell - 0.5f)) - 1);
      for (int x = xa; x <= xb; ++x) mask[g.index(x, y)] = value;
    }
  }
}

void drawSegment(const PlanGrid& g, const Vec2& a, const Vec2& b, std::vector<std::uint8_t>& mask, std::uint8_t value) {
  const float len = (b - a).norm();
  const int steps = std::max(1, int(std::ceil(len / (0.25f * g.cell))));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a + (b - a) * (float(i) / float(steps));
    const int x = int(std::floor((p.x() - g.origin.x()) / g.cell));
    const int y = int(std::floor((p.y() - g.origin.y()) / g.cell));
    if (g.inside(x, y)) mask[g.index(x, y)] = value;
  }
}

namespace {

float distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const float l2 = ab.squaredNorm();
  const float t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm();
}

void douglasPeucker(const std::vector<Vec2>& pts, std::size_t i, std::size_t j, float tol, std::vector<bool>& keep) {
  if (j <= i + 1) return;
  float best = -1;
  std::size_t at = i;
  for (std::size_t k = i + 1; k < j; ++k) {
    const float d = distanceToSegment(pts[k], pts[i], pts[j]);
    if (d > best) best = d, at = k;
  }
  if (best <= tol) return;
  keep[at] = true;
  douglasPeucker(pts, i, at, tol, keep);
  douglasPeucker(pts, at, j, tol, keep);
}

std::vector<Vec2> simplifyLoop(const std::vector<Vec2>& loop, float tol) {
  const std::size_t n = loop.size();
  if (n < 4) return loop;
  // Split the loop at its first point and the point farthest from it, then simplify both halves.
  std::size_t far = 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((loop[k] - loop[0]).squaredNorm() > (loop[far] - loop[0]).squaredNorm()) far = k;
  std::vector<Vec2> pts(loop.begin(), loop.end());
  pts.push_back(loop[0]);
  std::vector<bool> keep(pts.size(), false);
  keep[0] = keep[far] = keep[n] = true;
  douglasPeucker(pts, 0, far, tol, keep);
  douglasPeucker(pts, far, n, tol, keep);
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(pts[k]);
  return out.size() >= 3 ? out : loop;
}

}  // namespace

std::vector<Vec2> outlineOfCells(const PlanGrid& g, const std::vector<int>& labels, int label, float tolerance) {
  auto is = [&](int x, int y) { return g.inside(x, y) && labels[g.index(x, y)] == label; };
  const long long stride = g.width + 1;
  auto key = [&](int x, int y) { return (long long)y * stride + x; };
  // Directed boundary edges, interior on the left (counter-clockwise around each cell).
  struct Edge {
    int x0, y0, x1, y1;
    bool used = false;
  };
  std::vector<Edge> edges;
  std::unordered_map<long long, std::vector<int>> out_of;
  auto add = [&](int x0, int y0, int x1, int y1) {
    out_of[key(x0, y0)].push_back(int(edges.size()));
    edges.push_back({x0, y0, x1, y1});
  };
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!is(x, y)) continue;
      if (!is(x, y - 1)) add(x, y, x + 1, y);
      if (!is(x + 1, y)) add(x + 1, y, x + 1, y + 1);
      if (!is(x, y + 1)) add(x + 1, y + 1, x, y + 1);
      if (!is(x - 1, y)) add(x, y + 1, x, y);
    }
  std::vector<Vec2> best;
  double best_area = 0;
  for (std::size_t s = 0; s < edges.size(); ++s) {
    if (edges[s].used) continue;
    std::vector<Vec2> loop;
    int e = int(s);
    while (e >= 0 && !edges[std::size_t(e)].used) {
      Edge& ed = edges[std::size_t(e)];
      ed.used = true;
      loop.push_back(g.origin + Vec2(float(ed.x0), float(ed.y0)) * g.cell);
      // At a pinch (two cells touching at a corner) take the rightmost turn: the outer loop
      // then runs around both cells instead of splitting in two.
      const int dx = ed.x1 - ed.x0, dy = ed.y1 - ed.y0;
      int next = -1, best_turn = 2;
      for (int c : out_of[key(ed.x1, ed.y1)]) {
        const Edge& o = edges[std::size_t(c)];
        if (o.used) continue;
        const int ox = o.x1 - o.x0, oy = o.y1 - o.y0;
        const int cross = dx * oy - dy * ox;  // > 0 left, < 0 right
        const int turn = cross < 0 ? -1 : cross > 0 ? 1 : 0;
        if (turn < best_turn) best_turn = turn, next = c;
      }
      e = next;
    }
    const double a = signedArea(loop);
    if (a > best_area) best_area = a, best = std::move(loop);
  }
  if (best.empty()) return best;
  // Drop the cell corners on straight runs first, then simplify the staircases.
  std::vector<Vec2> corners;
  const std::size_t n = best.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = best[(i + n - 1) % n], b = best[i], c = best[(i + 1) % n];
    const Vec2 u = b - a, v = c - b;
    if (std::abs(u.x() * v.y() - u.y() * v.x()) > 1e-9f) corners.push_back(b);
  }
  return simplifyLoop(corners, tolerance);
}

}  // namespace emnav::assets
