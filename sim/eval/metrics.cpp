#include "sim/eval/metrics.h"

#include "sim/nav/nav_graph.h"

#include <algorithm>
#include <limits>

namespace emnav::sim {

double geodesicPathLength(const NavGraph& g, const std::vector<int>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += g.distance(path[i - 1], path[i]);
  return len;
}

std::vector<int> dropRepeats(const std::vector<int>& path) {
  std::vector<int> out;
  for (int v : path)
    if (out.empty() || out.back() != v) out.push_back(v);
  return out;
}

double dtwDistance(const NavGraph& g, const std::vector<int>& pred, const std::vector<int>& ref) {
  const std::size_t n = pred.size(), m = ref.size();
  const double inf = std::numeric_limits<double>::infinity();
  if (n == 0 || m == 0) return inf;
  std::vector<double> prev(m + 1, inf), cur(m + 1, inf);
  prev[0] = 0.0;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = inf;
    for (std::size_t j = 1; j <= m; ++j)
      cur[j] = g.distance(pred[i - 1], ref[j - 1]) + std::min({prev[j], cur[j - 1], prev[j - 1]});
    std::swap(prev, cur);
  }
  return prev[m];
}

double ndtw(const NavGraph& g, const std::vector<int>& pred, const std::vector<int>& ref, double threshold) {
  return std::exp(-dtwDistance(g, pred, ref) / (threshold * double(ref.size())));
}

double cls(const NavGraph& g, const std::vector<int>& pred, const std::vector<int>& ref, double threshold) {
  if (pred.empty() || ref.empty()) return 0.0;
  double coverage = 0.0;
  for (int r : ref) {
    double best = std::numeric_limits<double>::infinity();
    for (int p : pred) best = std::min(best, double(g.distance(r, p)));
    coverage += std::exp(-best / threshold);
  }
  coverage /= double(ref.size());
  const double expected = coverage * geodesicPathLength(g, ref);
  const double denom = expected + std::abs(expected - geodesicPathLength(g, pred));
  const double ls = denom > 0.0 ? expected / denom : 1.0;  // 0/0: both paths are single points
  return coverage * ls;
}

double distanceToRegion(const NavGraph& g, int v, const std::vector<int>& region) {
  double best = std::numeric_limits<double>::infinity();
  for (int e : region) best = std::min(best, double(g.distance(v, e)));
  return best;
}

EpisodeScore scoreEpisode(const NavGraph& g, const std::vector<int>& traj, const std::vector<int>& ref,
                          const std::vector<int>& goal_region, const MetricsConfig& cfg) {
  EpisodeScore s;
  s.scan = g.scan();
  const int start = ref.front(), goal = ref.back(), final_v = traj.back();
  s.steps = int(traj.size()) - 1;
  s.pl = geodesicPathLength(g, traj);
  s.ne = g.distance(final_v, goal);
  s.oracle_error = std::numeric_limits<double>::infinity();
  for (int v : traj) s.oracle_error = std::min(s.oracle_error, double(g.distance(v, goal)));
  s.shortest = g.distance(start, goal);
  s.sr = s.ne < cfg.success_distance ? 1.0 : 0.0;
  s.osr = s.oracle_error < cfg.success_distance ? 1.0 : 0.0;
  s.spl = s.sr > 0 ? s.shortest / std::max(s.pl, s.shortest) : 0.0;
  if (s.sr > 0 && s.shortest == 0.0 && s.pl == 0.0) s.spl = 1.0;  // start == goal and stayed: 0/0
  const std::vector<int> pred = dropRepeats(traj);
  s.dtw = dtwDistance(g, pred, ref);
  s.ndtw = std::exp(-s.dtw / (cfg.dtw_threshold * double(ref.size())));
  s.sdtw = s.sr * s.ndtw;
  s.cls = cls(g, pred, ref, cfg.cls_threshold);
  if (!goal_region.empty()) {
    s.ndh = true;
    s.progress = distanceToRegion(g, start, goal_region) - distanceToRegion(g, final_v, goal_region);
  }
  return s;
}

MetricsSummary summarize(const std::vector<EpisodeScore>& scores) {
  MetricsSummary m;
  m.episodes = int(scores.size());
  if (scores.empty()) return m;
  m.ndh = true;
  for (const auto& s : scores) {
    m.pl += s.pl;
    m.ne += s.ne;
    m.oracle_error += s.oracle_error;
    m.sr += s.sr;
    m.osr += s.osr;
    m.spl += s.spl;
    m.cls += s.cls;
    m.ndtw += s.ndtw;
    m.sdtw += s.sdtw;
    m.steps += s.steps;
    if (s.ndh) m.progress += s.progress;
    m.ndh = m.ndh && s.ndh;
  }
  const double n = double(scores.size());
  for (double* v :
       {&m.pl, &m.ne, &m.oracle_error, &m.sr, &m.osr, &m.spl, &m.cls, &m.ndtw, &m.sdtw, &m.progress, &m.steps})
    *v /= n;
  return m;
}

}  // namespace emnav::sim
