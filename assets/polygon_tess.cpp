#include "assets/polygon_tess.h"

#include <GL/glu.h>

#include <deque>

namespace emnav::assets {
namespace {

// What the GLU callbacks fill: GL_TRIANGLES only (the edge-flag callback forces it), so every
// three vertices are one triangle.
struct TessState {
  std::deque<std::array<GLdouble, 3>> combined;  // vertices GLU makes at intersections
  std::vector<Vec2> out;
};

void GLAPIENTRY onVertex(void* vertex, void* state) {
  const auto* v = static_cast<const GLdouble*>(vertex);
  static_cast<TessState*>(state)->out.emplace_back(float(v[0]), float(v[1]));
}
void GLAPIENTRY onEdgeFlag(GLboolean, void*) {}
void GLAPIENTRY onCombine(GLdouble coords[3], void* [4], GLfloat[4], void** out, void* state) {
  auto& s = *static_cast<TessState*>(state);
  s.combined.push_back({coords[0], coords[1], coords[2]});
  *out = s.combined.back().data();
}

}  // namespace

double signedArea(const Contour& c) {
  double a = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec2& p = c[i];
    const Vec2& q = c[(i + 1) % c.size()];
    a += double(p.x()) * q.y() - double(q.x()) * p.y();
  }
  return a * 0.5;
}

std::vector<std::array<Vec2, 3>> tessellateDifference(const std::vector<Contour>& keep,
                                                      const std::vector<Contour>& cut) {
  // Winding: keep contours oriented counter-clockwise (+1 each), cut contours clockwise (a
  // large negative weight through repetition is not possible in GLU, so): the rule
  // GLU_TESS_WINDING_POSITIVE keeps winding > 0. Overlapping keep contours add up (still
  // > 0); a point under a cut is at most (#keep - #cut overlapping). To let one cut remove
  // every keep, each cut contour is given as many times as there are keep contours.
  std::deque<std::array<GLdouble, 3>> input;
  TessState state;
  GLUtesselator* tess = gluNewTess();
  gluTessCallback(tess, GLU_TESS_VERTEX_DATA, reinterpret_cast<void(GLAPIENTRY*)()>(&onVertex));
  gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<void(GLAPIENTRY*)()>(&onEdgeFlag));
  gluTessCallback(tess, GLU_TESS_COMBINE_DATA, reinterpret_cast<void(GLAPIENTRY*)()>(&onCombine));
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  gluTessNormal(tess, 0, 0, 1);
  gluTessBeginPolygon(tess, &state);
  auto contour = [&](const Contour& c, bool ccw) {
    if (c.size() < 3) return;
    const bool is_ccw = signedArea(c) > 0;
    gluTessBeginContour(tess);
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& p = (is_ccw == ccw) ? c[k] : c[c.size() - 1 - k];
      input.push_back({double(p.x()), double(p.y()), 0.0});
      gluTessVertex(tess, input.back().data(), input.back().data());
    }
    gluTessEndContour(tess);
  };
  for (const auto& c : keep) contour(c, true);
  for (const auto& c : cut)
    for (std::size_t r = 0; r < std::max<std::size_t>(1, keep.size()); ++r) contour(c, false);
  gluTessEndPolygon(tess);
  gluDeleteTess(tess);

  std::vector<std::array<Vec2, 3>> tris;
  for (std::size_t i = 0; i + 2 < state.out.size(); i += 3) {
    std::array<Vec2, 3> t{state.out[i], state.out[i + 1], state.out[i + 2]};
    const float a = (t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x();
    if (a < 0) std::swap(t[1], t[2]);
    if (std::abs(a) > 1e-10f) tris.push_back(t);
  }
  return tris;
}

}  // namespace emnav::assets
