#include "assets/region_match.h"

#include "assets/plan_grid.h"

#include <algorithm>
#include <cmath>

namespace emnav::assets {

float roomIoU(const Region& a, const Region& b, float cell) {
  if (std::abs(a.floor_z - b.floor_z) > 0.5f || a.polygon.size() < 3 || b.polygon.size() < 3) return 0.0f;
  Vec2 lo[2], hi[2];
  for (int k = 0; k < 2; ++k) {
    lo[k] = Vec2::Constant(INFINITY), hi[k] = Vec2::Constant(-INFINITY);
    for (const Vec2& p : (k == 0 ? a : b).polygon) lo[k] = lo[k].cwiseMin(p), hi[k] = hi[k].cwiseMax(p);
  }
  if ((lo[0].array() > hi[1].array()).any() || (lo[1].array() > hi[0].array()).any()) return 0.0f;  // apart
  const PlanGrid g = PlanGrid::covering(lo[0].cwiseMin(lo[1]), hi[0].cwiseMax(hi[1]), cell, 1);
  std::vector<std::uint8_t> ma(g.size(), 0), mb(g.size(), 0);
  fillPolygon(g, a.polygon, ma);
  fillPolygon(g, b.polygon, mb);
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < g.size(); ++i) inter += ma[i] && mb[i], uni += ma[i] || mb[i];
  return uni ? float(double(inter) / double(uni)) : 0.0f;
}

std::vector<RoomMatch> matchRooms(const std::vector<Region>& truth, const std::vector<Region>& candidates, float cell) {
  std::vector<RoomMatch> out;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    RoomMatch m;
    m.truth = int(t);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const float iou = roomIoU(truth[t], candidates[c], cell);
      if (iou > m.iou) m.iou = iou, m.best = int(c);
    }
    out.push_back(m);
  }
  return out;
}

float shareMatched(const std::vector<RoomMatch>& matches, float threshold) {
  if (matches.empty()) return 1.0f;
  const auto n = std::count_if(matches.begin(), matches.end(), [&](const RoomMatch& m) { return m.iou >= threshold; });
  return float(n) / float(matches.size());
}

}  // namespace emnav::assets
