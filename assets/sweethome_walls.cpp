#include "assets/sweethome_walls.h"

#include <algorithm>
#include <cmath>

namespace emnav::assets {
namespace {

// Sutherland-Hodgman: the part of convex polygon `poly` inside convex counter-clockwise `clip`.
std::vector<Vec2> clipConvex(std::vector<Vec2> poly, const std::array<Vec2, 4>& clip) {
  for (std::size_t e = 0; e < clip.size() && !poly.empty(); ++e) {
    const Vec2 a = clip[e], b = clip[(e + 1) % clip.size()];
    auto side = [&](const Vec2& p) { return (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(); };
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
      const float sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    poly = std::move(out);
  }
  return poly;
}

struct Segment {
  Vec2 a, b;           // emnav metres
  float top_a, top_b;  // wall top at a and b (metres, absolute)
};

// The straight pieces of a wall (12 per half turn for round ones), ends lengthened at joins.
std::vector<Segment> segmentsOf(const SweetHomeWall& w, float base_z, float h0, float h1) {
  std::vector<Vec2> pts;  // plan cm
  if (std::abs(w.arc_extent) > 1e-3f) {
    // The arc's centre on the chord's bisector (Sweet Home 3D's Wall.getArcCircleCenter).
    const Vec2 s = w.start, e = w.end;
    const float chord = (e - s).norm();
    const float ext = w.arc_extent;
    const float theta = std::abs(ext) > float(M_PI) ? -(float(M_PI) + ext) / 2 : (float(M_PI) - ext) / 2;
    const float d = -std::tan(theta) * chord / 2;
    const float phi = std::atan2(s.x() - e.x(), e.y() - s.y());
    const Vec2 c = (s + e) / 2 + d * Vec2(std::cos(phi), std::sin(phi));
    const float a0 = std::atan2(s.y() - c.y(), s.x() - c.x());
    const float r = (s - c).norm();
    // Sweep from start by +ext or -ext, whichever ends at the wall's end.
    const Vec2 plus = c + r * Vec2(std::cos(a0 + ext), std::sin(a0 + ext));
    const float sweep =
        (plus - e).norm() < (c + r * Vec2(std::cos(a0 - ext), std::sin(a0 - ext)) - e).norm() ? ext : -ext;
    const int n = std::max(2, int(std::ceil(std::abs(ext) / float(M_PI) * 12)));
    for (int i = 0; i <= n; ++i) {
      const float a = a0 + sweep * float(i) / float(n);
      pts.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    }
    pts.front() = s;
    pts.back() = e;
  } else {
    pts = {w.start, w.end};
  }
  std::vector<Segment> segs;
  float total = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) total += (pts[i + 1] - pts[i]).norm();
  float along = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const float len = (pts[i + 1] - pts[i]).norm();
    if (len < 1e-3f) continue;
    auto top = [&](float t) { return base_z + (h0 + (h1 - h0) * (total > 0 ? t / total : 0)) * 0.01f; };
    segs.push_back({fromPlan(pts[i]), fromPlan(pts[i + 1]), top(along), top(along + len)});
    along += len;
  }
  if (!segs.empty()) {
    const float half = w.thickness * 0.005f;
    if (w.joined_start) {
      const Vec2 dir = (segs.front().b - segs.front().a).normalized();
      segs.front().a -= dir * half;
    }
    if (w.joined_end) {
      const Vec2 dir = (segs.back().b - segs.back().a).normalized();
      segs.back().b += dir * half;
    }
  }
  return segs;
}

// A quad whose front faces `outward`.
void face(SceneBuilder& b, const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& outward, int m,
          int o) {
  if ((p1 - p0).cross(p2 - p0).dot(outward) >= 0 && (p2 - p0).cross(p3 - p0).dot(outward) >= 0)
    b.quad(p0, p1, p2, p3, m, o);
  else
    b.quad(p3, p2, p1, p0, m, o);
}

// A prism over the wall piece [u0, u1] of segment a->b (u in metres from a), half-thickness
// h, from z_lo to a top at (t0 at u0, t1 at u1).
void prism(SceneBuilder& b, const Vec2& a, const Vec2& dir, float h, float u0, float u1, float z_lo, float t0, float t1,
           int m, int o) {
  if (t0 - z_lo < 1e-3f && t1 - z_lo < 1e-3f) return;
  const Vec2 n(-dir.y(), dir.x());
  const Vec2 s = a + dir * u0, e = a + dir * u1;
  const Vec3 Ls0(s.x() + n.x() * h, s.y() + n.y() * h, z_lo), Rs0(s.x() - n.x() * h, s.y() - n.y() * h, z_lo);
  const Vec3 Le0(e.x() + n.x() * h, e.y() + n.y() * h, z_lo), Re0(e.x() - n.x() * h, e.y() - n.y() * h, z_lo);
  const Vec3 Ls1(Ls0.x(), Ls0.y(), t0), Rs1(Rs0.x(), Rs0.y(), t0), Le1(Le0.x(), Le0.y(), t1), Re1(Re0.x(), Re0.y(), t1);
  const Vec3 N(n.x(), n.y(), 0), D(dir.x(), dir.y(), 0);
  face(b, Ls0, Le0, Le1, Ls1, N, m, o);
  face(b, Rs0, Re0, Re1, Rs1, -N, m, o);
  face(b, Ls0, Rs0, Rs1, Ls1, -D, m, o);
  face(b, Le0, Re0, Re1, Le1, D, m, o);
  face(b, Ls1, Le1, Re1, Rs1, Vec3::UnitZ(), m, o);
  face(b, Ls0, Le0, Re0, Rs0, -Vec3::UnitZ(), m, o);
}

}  // namespace

std::array<Vec2, 4> pieceFootprint(const SweetHomePiece& p) {
  const Vec2 c = fromPlan(Vec2(p.x, p.y));
  const float hw = p.width * 0.005f, hd = p.depth * 0.005f;
  const float cs = std::cos(-p.angle), sn = std::sin(-p.angle);
  auto at = [&](float dx, float dy) { return Vec2(c.x() + cs * dx - sn * dy, c.y() + sn * dx + cs * dy); };
  return {at(-hw, -hd), at(hw, -hd), at(hw, hd), at(-hw, hd)};
}

void addSweetHomeWall(SceneBuilder& b, const SweetHomeWall& w, float base_z, float height_start, float height_end,
                      const std::vector<WallOpening>& openings, int material, int object) {
  const float h = w.thickness * 0.005f;
  for (const Segment& seg : segmentsOf(w, base_z, height_start, height_end)) {
    const float len = (seg.b - seg.a).norm();
    const Vec2 dir = (seg.b - seg.a) / len, n(-dir.y(), dir.x());
    const std::array<Vec2, 4> rect = {seg.a - n * h, seg.b - n * h, seg.b + n * h, seg.a + n * h};
    struct Cut {
      float u0, u1, z0, z1;
    };
    std::vector<Cut> cuts;
    std::vector<float> breaks = {0.0f, len};
    for (const WallOpening& op : openings) {
      const std::vector<Vec2> part = clipConvex(std::vector<Vec2>(rect.begin(), rect.end()), op.footprint);
      if (part.size() < 3) continue;
      float u0 = len, u1 = 0;
      for (const Vec2& p : part) {
        const float u = (p - seg.a).dot(dir);
        u0 = std::min(u0, u), u1 = std::max(u1, u);
      }
      u0 = std::max(0.0f, u0), u1 = std::min(len, u1);
      if (u1 - u0 < 0.01f) continue;
      cuts.push_back({u0, u1, op.z0, op.z1});
      breaks.push_back(u0), breaks.push_back(u1);
    }
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end(), [](float x, float y) { return y - x < 1e-4f; }),
                 breaks.end());
    auto top = [&](float u) { return seg.top_a + (seg.top_b - seg.top_a) * (u / len); };
    for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
      const float u0 = breaks[k], u1 = breaks[k + 1], mid = (u0 + u1) / 2;
      std::vector<std::pair<float, float>> gaps;
      for (const Cut& c : cuts)
        if (c.u0 <= mid && mid <= c.u1) gaps.emplace_back(c.z0, c.z1);
      std::sort(gaps.begin(), gaps.end());
      float z = base_z;  // the solid runs from z up to the next gap
      for (const auto& [g0, g1] : gaps) {
        if (g0 > z + 1e-3f)
          prism(b, seg.a, dir, h, u0, u1, z, std::min(g0, top(u0)), std::min(g0, top(u1)), material, object);
        z = std::max(z, g1);
      }
      if (top(u0) > z + 1e-3f || top(u1) > z + 1e-3f)
        prism(b, seg.a, dir, h, u0, u1, z, std::max(z, top(u0)), std::max(z, top(u1)), material, object);
    }
  }
}

}  // namespace emnav::assets
