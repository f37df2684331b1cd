// The official metrics on a hand-built graph, against values computed by hand.
//
// Graph (all nodes on the y axis except s; edge lengths = euclidean):
//   n0 (y=0) - n1 (y=2) - q (y=2.9) - m (y=3.1) - n2 (y=4) - n3 (y=6),  plus n1 - n2 (2 m)
//   s at (5, 2), joined to n1 only (5 m): a dead-end side branch for detours.
// Geodesic distance between chain nodes = |dy|; d(s, chain y) = 5 + |2 - y|.
// Reference R = [n0, n1, n2, n3]: |R| = 4, PL(R) = 6, goal n3, shortest start-goal 6.
#include "sim/eval/metrics.h"
#include "sim/nav/nav_graph.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav::sim;

namespace {

enum { n0, n1, q, m, n2, n3, s };

NavGraph lineGraph() {
  std::vector<NavNode> nodes;
  const float ys[] = {0.0f, 2.0f, 2.9f, 3.1f, 4.0f, 6.0f};
  const char* names[] = {"n0", "n1", "q", "m", "n2", "n3"};
  for (int i = 0; i < 6; ++i) {
    NavNode n;
    n.id = names[i];
    n.position = Vec3(0.0f, ys[i], 1.5f);
    nodes.push_back(n);
  }
  NavNode side;
  side.id = "s";
  side.position = Vec3(5.0f, 2.0f, 1.5f);
  nodes.push_back(side);
  return NavGraph("line", nodes, {{n0, n1}, {n1, q}, {q, m}, {m, n2}, {n2, n3}, {n1, n2}, {n1, s}});
}

const std::vector<int> kRef = {n0, n1, n2, n3};
constexpr double kTol = 1e-5;

// Every metric of one episode against its hand-computed value: exact for SR and OSR, and
// for an SPL or SDTW of 0 (a failed episode scores exactly 0); within kTol otherwise.
struct Scores {
  double pl, ne, sr, osr, spl, dtw, ndtw, sdtw, cls;
};
void expectScores(const EpisodeScore& e, const Scores& want) {
  EXPECT_NEAR(e.pl, want.pl, kTol);
  EXPECT_NEAR(e.ne, want.ne, kTol);
  EXPECT_EQ(e.sr, want.sr);
  EXPECT_EQ(e.osr, want.osr);
  EXPECT_NEAR(e.spl, want.spl, want.spl == 0.0 ? 0.0 : kTol);
  EXPECT_NEAR(e.dtw, want.dtw, kTol);
  EXPECT_NEAR(e.ndtw, want.ndtw, kTol);
  EXPECT_NEAR(e.sdtw, want.sdtw, want.sdtw == 0.0 ? 0.0 : kTol);
  EXPECT_NEAR(e.cls, want.cls, kTol);
}

}  // namespace

TEST(TaskMetrics, GraphDistancesAreTheOnesTheHandValuesAssume) {
  const NavGraph g = lineGraph();
  EXPECT_NEAR(g.distance(n0, n3), 6.0, kTol);
  EXPECT_NEAR(g.distance(m, n3), 2.9, kTol);
  EXPECT_NEAR(g.distance(q, n3), 3.1, kTol);
  EXPECT_NEAR(g.distance(s, n3), 9.0, kTol);
}

TEST(TaskMetrics, PredictionEqualToReference) {
  const NavGraph g = lineGraph();
  // PL 6, NE 0, SR = OSR = 1, SPL 6/6 = 1, DTW 0 -> nDTW = SDTW = 1,
  // coverage 1, expected 6, LS 6/(6+0) = 1 -> CLS 1.
  const EpisodeScore e = scoreEpisode(g, kRef, kRef);
  expectScores(e, {6.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0});
  EXPECT_EQ(e.steps, 3);
}

TEST(TaskMetrics, TurningInPlaceRepeatsChangeNothing) {
  const NavGraph g = lineGraph();
  // A leaderboard trajectory repeats the viewpoint while turning: same PL, DTW, CLS.
  const EpisodeScore e = scoreEpisode(g, {n0, n0, n0, n1, n1, n2, n3, n3}, kRef);
  expectScores(e, {6.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0});
  EXPECT_EQ(e.steps, 7);
}

TEST(TaskMetrics, StopAtStart) {
  const NavGraph g = lineGraph();
  // PL 0, NE 6, SR = OSR = SPL = 0. DTW: the single point matched to every reference node,
  // 0 + 2 + 4 + 6 = 12 -> nDTW = exp(-12 / (3 * 4)) = exp(-1) = 0.367879, SDTW 0.
  // coverage = (1 + e^(-2/3) + e^(-4/3) + e^(-2)) / 4 = 0.478087; expected = 2.868524;
  // LS = 2.868524 / (2.868524 + |2.868524 - 0|) = 0.5 -> CLS = 0.239044.
  const EpisodeScore e = scoreEpisode(g, {n0}, kRef);
  expectScores(e, {0.0, 6.0, 0.0, 0.0, 0.0, 12.0, 0.367879, 0.0, 0.239044});
}

TEST(TaskMetrics, Ending2Point9MetresFromGoalSucceeds) {
  const NavGraph g = lineGraph();
  // P = [n0, n1, q, m] (y 0, 2, 2.9, 3.1): PL 3.1, NE 2.9 < 3 -> SR 1, OSR 1,
  // SPL = 6 / max(3.1, 6) = 1 (the official formula uses the shortest distance, 6).
  // DTW table (rows P, cols R):      0    2    4    6
  //   0                              0    2    6   12
  //   2                              2    0    2    6
  //   2.9                          4.9  0.9  1.1  4.2
  //   3.1                          8.0  2.0  1.8  4.0   -> DTW 4, nDTW = exp(-4/12) = 0.716531
  // coverage = (1 + 1 + e^(-0.9/3) + e^(-2.9/3)) / 4 = 0.780292, expected = 4.681750,
  // LS = 4.681750 / (4.681750 + 1.581750) = 0.747465 -> CLS = 0.583241.
  const EpisodeScore e = scoreEpisode(g, {n0, n1, q, m}, kRef);
  expectScores(e, {3.1, 2.9, 1.0, 1.0, 1.0, 4.0, 0.716531, 0.716531, 0.583241});
}

TEST(TaskMetrics, Ending3Point1MetresFromGoalFails) {
  const NavGraph g = lineGraph();
  // P = [n0, n1, q]: PL 2.9, NE 3.1 >= 3 -> SR = OSR = SPL = SDTW = 0.
  // DTW last row (q, y 2.9): 4.9 0.9 1.1 4.2 -> DTW 4.2, nDTW = exp(-4.2/12) = 0.704688.
  // coverage = (2 + e^(-1.1/3) + e^(-3.1/3)) / 4 = 0.762215, expected 4.573289,
  // LS = 4.573289 / (4.573289 + 1.673289) = 0.732127 -> CLS = 0.558038.
  const EpisodeScore e = scoreEpisode(g, {n0, n1, q}, kRef);
  expectScores(e, {2.9, 3.1, 0.0, 0.0, 0.0, 4.2, 0.704688, 0.0, 0.558038});
}

TEST(TaskMetrics, LongDetour) {
  const NavGraph g = lineGraph();
  // P = [n0, n1, s, n1, n2, n3]: PL = 2 + 5 + 5 + 2 + 2 = 16, NE 0, SR 1,
  // SPL = 6 / 16 = 0.375. DTW (costs of s: 7 5 7 9):
  //   0: 0 2 6 12 | 2: 2 0 2 6 | s: 9 5 7 11 | 2: 11 5 7 11 | 4: 15 7 5 7 | 6: 21 11 7 5
  // -> DTW 5, nDTW = exp(-5/12) = 0.659241 = SDTW. coverage 1, expected 6,
  // LS = 6 / (6 + 10) = 0.375 -> CLS 0.375.
  const EpisodeScore e = scoreEpisode(g, {n0, n1, s, n1, n2, n3}, kRef);
  expectScores(e, {16.0, 0.0, 1.0, 1.0, 0.375, 5.0, 0.659241, 0.659241, 0.375});
}

TEST(TaskMetrics, OracleSuccessWhenPassingTheGoal) {
  const NavGraph g = lineGraph();
  // P = [n0, n1, n2, n3, n2, n1]: stops 4 m away (NE 4, SR 0) after passing the goal (OSR 1).
  const EpisodeScore e = scoreEpisode(g, {n0, n1, n2, n3, n2, n1}, kRef);
  EXPECT_NEAR(e.ne, 4.0, kTol);
  EXPECT_NEAR(e.oracle_error, 0.0, kTol);
  EXPECT_EQ(e.sr, 0.0);
  EXPECT_EQ(e.osr, 1.0);
  EXPECT_EQ(e.spl, 0.0);
}

TEST(TaskMetrics, OneNodeReference) {
  const NavGraph g = lineGraph();
  // R = [n2]. Staying: PL 0, NE 0, SR 1; SPL's 0/0 and CLS's 0/0 are defined as 1
  // (numpy would give nan); DTW 0 -> nDTW 1.
  EpisodeScore e = scoreEpisode(g, {n2}, {n2});
  EXPECT_EQ(e.sr, 1.0);
  EXPECT_NEAR(e.spl, 1.0, kTol);
  EXPECT_NEAR(e.ndtw, 1.0, kTol);
  EXPECT_NEAR(e.cls, 1.0, kTol);
  // Moving on to n3: PL 2, NE 2 -> SR 1 but SPL = 0 / max(2, 0) = 0;
  // DTW = d(n2,n2) + d(n3,n2) = 2 -> nDTW = exp(-2/3) = 0.513417;
  // coverage 1, expected 0 -> LS = 0 / (0 + 2) = 0 -> CLS 0.
  e = scoreEpisode(g, {n2, n3}, {n2});
  EXPECT_NEAR(e.pl, 2.0, kTol);
  EXPECT_EQ(e.sr, 1.0);
  EXPECT_NEAR(e.spl, 0.0, kTol);
  EXPECT_NEAR(e.ndtw, 0.513417, 1e-5);
  EXPECT_NEAR(e.cls, 0.0, kTol);
}

TEST(TaskMetrics, NdhGoalProgress) {
  const NavGraph g = lineGraph();
  // Goal region {n2, n3}: from the start min distance 4 (to n2).
  // Ending at m: 4 - 0.9 = 3.1; at the start: 0; at n3: 4 - 0 = 4; in the side branch s:
  // 4 - d(s, n2) = 4 - 7 = -3 (moved away).
  const std::vector<int> region = {n2, n3};
  EXPECT_NEAR(scoreEpisode(g, {n0, n1, q, m}, kRef, region).progress, 3.1, kTol);
  EXPECT_NEAR(scoreEpisode(g, {n0}, kRef, region).progress, 0.0, kTol);
  EXPECT_NEAR(scoreEpisode(g, {n0, n1, n2, n3}, kRef, region).progress, 4.0, kTol);
  EXPECT_NEAR(scoreEpisode(g, {n0, n1, s}, kRef, region).progress, -3.0, kTol);
  EXPECT_TRUE(std::isnan(scoreEpisode(g, {n0}, kRef).progress));  // VLN: no progress
}

TEST(TaskMetrics, SummaryIsTheMeanOfEpisodes) {
  const NavGraph g = lineGraph();
  // SR of {success, failure} = 0.5; SPL mean (1 + 0) / 2; PL mean (6 + 0) / 2.
  const MetricsSummary m = summarize({scoreEpisode(g, kRef, kRef), scoreEpisode(g, {n0}, kRef)});
  EXPECT_EQ(m.episodes, 2);
  EXPECT_NEAR(m.sr, 0.5, kTol);
  EXPECT_NEAR(m.spl, 0.5, kTol);
  EXPECT_NEAR(m.pl, 3.0, kTol);
  EXPECT_NEAR(m.ne, 3.0, kTol);
  EXPECT_FALSE(m.ndh);
}
