// The official VLN / NDH navigation metrics on a NavGraph (geodesic distances, metres):
//   PL    trajectory length: sum of geodesic distances between consecutive viewpoints
//   NE    navigation error: distance(final, goal), goal = reference.back()
//   SR    NE < 3.0                                  (R2R eval.py, error_margin)
//   OSR   min over trajectory viewpoints of distance(v, goal) < 3.0
//   SPL   SR * d(start, goal) / max(PL, d(start, goal)) - the shortest start-goal distance,
//         not the reference path's length
//   CLS   coverage * LS (Jain et al. 2019, d_th = 3.0):
//         coverage = mean_r exp(-min_p d(r, p) / d_th); expected = coverage * PL(reference);
//         LS = expected / (expected + |expected - PL(prediction)|)
//   nDTW  exp(-DTW(prediction, reference) / (3.0 * |reference|)) (Ilharco et al. 2019)
//   SDTW  SR * nDTW
//   progress (NDH)  min_e d(start, e) - min_e d(final, e) over the goal region (end_panos)
// A leaderboard trajectory repeats a viewpoint while the agent turns in place; PL, NE and OSR
// are unaffected, and CLS and DTW are computed on the trajectory with consecutive repeats
// removed (so that turning in place does not add DTW cost).
// One case the official formulas leave undefined (numpy gives nan): CLS with a one-node
// reference and a prediction that never moves (expected = PL = 0) - here LS = 1, so CLS =
// coverage.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace emnav::sim {

class NavGraph;

struct MetricsConfig {
  double success_distance = 3.0;  // SR, OSR, SPL, SDTW
  double dtw_threshold = 3.0;     // nDTW normaliser
  double cls_threshold = 3.0;     // CLS d_th
};

struct EpisodeScore {
  std::string id;
  std::string scan;
  bool ndh = false;
  int steps = 0;  // trajectory entries - 1 (R2R's trajectory_steps)
  double pl = 0, ne = 0, oracle_error = 0, shortest = 0;
  double sr = 0, osr = 0, spl = 0, cls = 0, ndtw = 0, sdtw = 0, dtw = 0;
  double progress = NAN;  // NDH only
};

// Node-index paths on g. The trajectory starts at the reference start (checked by callers).
double geodesicPathLength(const NavGraph& g, const std::vector<int>& path);
std::vector<int> dropRepeats(const std::vector<int>& path);
double dtwDistance(const NavGraph& g, const std::vector<int>& prediction, const std::vector<int>& reference);
double ndtw(const NavGraph& g, const std::vector<int>& prediction, const std::vector<int>& reference,
            double threshold = 3.0);
double cls(const NavGraph& g, const std::vector<int>& prediction, const std::vector<int>& reference,
           double threshold = 3.0);
// min over the region of distance(v, e).
double distanceToRegion(const NavGraph& g, int v, const std::vector<int>& region);

// All metrics of one episode. `goal_region` non-empty makes it an NDH episode (progress).
EpisodeScore scoreEpisode(const NavGraph& g, const std::vector<int>& trajectory, const std::vector<int>& reference,
                          const std::vector<int>& goal_region = {}, const MetricsConfig& cfg = {});

struct MetricsSummary {
  int episodes = 0;
  bool ndh = false;  // progress is meaningful (all episodes NDH)
  double pl = 0, ne = 0, oracle_error = 0, sr = 0, osr = 0, spl = 0, cls = 0, ndtw = 0, sdtw = 0, progress = 0,
         steps = 0;
};
MetricsSummary summarize(const std::vector<EpisodeScore>& scores);

}  // namespace emnav::sim
