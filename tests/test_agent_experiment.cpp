// `emnav experiment`'s statistics on their own (agent/experiment/contrast.h, student_t.h,
// experiment_tables.h, experiment_plan.h): simulated experiments with a known difference, in
// four regimes of where the variation lies, show the 95 % interval covering the truth 94-97.5 %
// of the time and no wider than it must be; a cell is the mean ± sample standard deviation over
// seeds with the per-seed values; verdicts follow the intervals' sides of 0; the same settings
// name the same run folder whatever their order.
#include "agent/experiment/contrast.h"
#include "agent/experiment/experiment_doc.h"
#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_tables.h"
#include "agent/experiment/student_t.h"
#include "tests/support/error_of.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace emnav::agent;
using emnav::test::errorOf;

namespace {

// Where an experiment's variation lies (standard deviations, in the metric's units): each run's
// seed effect (per arm), the configurations' house-by-house difference (the part of a house's
// effect that is not shared by both), and the seed x house interaction with the episode noise.
struct Regime {
  const char* name;
  double seed_a, seed_b, house, interaction;
  // The widest interval allowed, against the oracle's. 1.25 where the data tell the variance;
  // where one arm's 5 seeds carry nearly all of it, no valid interval can be that narrow: the
  // variance is known to 4 degrees of freedom, and t(4) x E[s] / sigma = 2.776 x 0.94 = 2.61
  // against the oracle's 1.96, 1.33x (Welch's problem; the normal quantile would cover ~88 %).
  double max_width = 1.25;
};

// Two strategies scored on the same H houses (a shared house effect cancels in the contrast),
// S seeds each; the truth is `truth`. Houses hold 40-80 episodes (their weights).
struct Simulated {
  std::vector<ContrastTerm> terms;
  double true_variance = 0;
};
Simulated simulate(std::mt19937_64& rng, const Regime& r, double truth, int S, int H) {
  std::normal_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> episodes(40, 80);
  const std::size_t houses = std::size_t(H);
  std::vector<double> n(houses), shared(houses);
  double total = 0;
  for (std::size_t h = 0; h < houses; ++h) n[h] = episodes(rng), shared[h] = 10 * unit(rng), total += n[h];
  double sum_w2 = 0;
  for (double x : n) sum_w2 += (x / total) * (x / total);
  Simulated out;
  for (int arm = 0; arm < 2; ++arm) {
    ContrastTerm t;
    t.weight = arm == 0 ? 1 : -1, t.house_group = 0, t.seed_group = arm, t.episodes = n;
    const double seed_sd = arm == 0 ? r.seed_a : r.seed_b;
    std::vector<double> own(houses);  // this configuration's own house effects
    for (auto& g : own) g = r.house / std::sqrt(2.0) * unit(rng);
    for (int s = 0; s < S; ++s) {
      const double seed = seed_sd * unit(rng);
      std::vector<double> row(houses);
      for (int h = 0; h < H; ++h)
        row[std::size_t(h)] =
            (arm == 0 ? truth : 0.0) + shared[std::size_t(h)] + own[std::size_t(h)] + seed + r.interaction * unit(rng);
      t.values.push_back(row);
    }
    out.terms.push_back(t);
    out.true_variance += seed_sd * seed_sd / S + sum_w2 * r.interaction * r.interaction / S;
  }
  out.true_variance += sum_w2 * r.house * r.house;
  return out;
}

struct Coverage {
  double rate = 0, width_ratio = 0;
};
// Over `replicates` simulated experiments: how often the interval covers the truth, and its
// mean width against the oracle's (the estimate ± 1.96 true standard errors).
Coverage coverage(const Regime& r, int S, int H, int replicates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double truth = 3.0;
  int covered = 0;
  double width = 0, oracle = 0;
  for (int i = 0; i < replicates; ++i) {
    const Simulated sim = simulate(rng, r, truth, S, H);
    const ContrastInterval ci = contrastInterval(sim.terms);
    covered += ci.lo <= truth && truth <= ci.hi;
    width += ci.hi - ci.lo;
    oracle += 2 * 1.959964 * std::sqrt(sim.true_variance);
  }
  return {double(covered) / replicates, width / oracle};
}

const Regime kRegimes[] = {
    {"small equal seed noise", 0.5, 0.5, 4.0, 3.0},
    {"dominant seed noise", 4.0, 4.0, 1.0, 2.0},
    {"one noisy arm", 5.0, 0.5, 1.0, 2.0, 1.35},
    {"seed x house interaction", 1.0, 1.0, 1.0, 10.0},
};

}  // namespace

TEST(AgentExperiment, StudentTQuantilesMatchTheTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.3027, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.7764, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.975, 8), 2.3060, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.975, 29), 2.0452, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.975, 1e9), 1.9600, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.025, 4), -2.7764, 1e-3);
  EXPECT_NEAR(studentTQuantile(0.95, 2.5), 2.5582, 1e-3);  // fractional degrees of freedom (by quadrature)
  EXPECT_NEAR(studentTCdf(0, 3), 0.5, 1e-12);
}

// 2,000 simulated experiments per regime, at the protocol's 5 seeds and 30 test houses.
TEST(AgentExperiment, TheIntervalCoversNewSeedsOnNewHousesInEveryRegime) {
  std::uint64_t seed = 1;
  for (const Regime& r : kRegimes) {
    const Coverage c = coverage(r, 5, 30, 2000, seed++);
    std::printf("%-26s 5 seeds: coverage %.3f, width %.2fx the oracle's\n", r.name, c.rate, c.width_ratio);
    EXPECT_GE(c.rate, 0.94) << r.name;
    EXPECT_LE(c.rate, 0.975) << r.name;
    EXPECT_LE(c.width_ratio, r.max_width) << r.name;
  }
  // Three seeds (the protocol's other claims): still covered; wider, as 2 degrees of freedom
  // per arm make it.
  for (const Regime& r : kRegimes) {
    const Coverage c = coverage(r, 3, 30, 2000, seed++);
    std::printf("%-26s 3 seeds: coverage %.3f, width %.2fx the oracle's\n", r.name, c.rate, c.width_ratio);
    EXPECT_GE(c.rate, 0.94) << r.name;
    EXPECT_LE(c.rate, 0.975) << r.name;
  }
}

TEST(AgentExperiment, TheEstimateIsTheDifferenceOfEpisodeWeightedMeansAndVerdictsFollowTheIntervals) {
  ContrastTerm a{1, {{1.0, 0.0}, {0.5, 0.0}}, {3, 1}, 0, 0}, b{-1, {{0.25, 0.25}, {0.25, 0.25}}, {3, 1}, 0, 1};
  // a: seeds 0.75 and 0.375 -> 0.5625; b: 0.25.
  const ContrastInterval ci = contrastInterval({a, b});
  EXPECT_DOUBLE_EQ(ci.estimate, 0.3125);
  EXPECT_LT(ci.lo, ci.estimate);
  EXPECT_GT(ci.hi, ci.estimate);
  // One seed: the seed variance is unknown, the interval unbounded.
  const ContrastInterval one = contrastInterval({ContrastTerm{1, {{1.0, 0.0}}, {3, 1}, 0, 0}, b});
  EXPECT_TRUE(std::isinf(one.hi) && std::isinf(one.lo));
  EXPECT_EQ(comparisonVerdict(one), "not resolved");
  EXPECT_EQ(comparisonVerdict({0.2, 0.1, 0.3}), "holds");
  EXPECT_EQ(comparisonVerdict({-0.2, -0.3, -0.1}), "reversed");
  EXPECT_EQ(comparisonVerdict({0.2, -0.1, 0.3}), "not resolved");
  EXPECT_EQ(claimVerdict({"holds", "holds"}), "holds");
  EXPECT_EQ(claimVerdict({"reversed", "reversed"}), "reversed");
  EXPECT_EQ(claimVerdict({"holds", "not resolved", "reversed"}), "mixed");
  EXPECT_EQ(claimVerdict({"holds", "not resolved"}), "not resolved");
  EXPECT_EQ(claimVerdict({"not resolved"}), "not resolved");
}

TEST(AgentExperiment, CellsAreMeanAndSampleStdOverSeedsWithThePerSeedValues) {
  EXPECT_EQ(formatCell({{1, 0.5}, {2, 0.6}}, "sr"), "55.0 ± 7.1 (50.0, 60.0)");
  EXPECT_EQ(formatCell({{1, 3.0}, {2, 4.0}, {3, 5.0}}, "progress"), "4.00 ± 1.00 (3.00, 4.00, 5.00)");
  EXPECT_EQ(formatCell({}, "sr"), "not yet run");
}

TEST(AgentExperiment, SameSettingsNameTheSameRunFolderAndPlansShareThem) {
  EXPECT_EQ(configurationKey({"--task", "vln,ndh", "--env-loss", "none"}),
            configurationKey({"--env-loss", "none", "--task", "vln,ndh"}));
  EXPECT_EQ(configurationKey({"--task", "vln,ndh", "--env-loss", "none", "--separate-encoders"}),
            "env-loss=none_separate-encoders_task=vln+ndh");
  // Plans share configurations (table1 and env: ST-RCM and ST-RCM + EnvAg; ndh-inputs and
  // encoders: MT-RCM + EnvAg with each input); `paper` lists each configuration once: 6 of
  // table1, 2 more of env, 6 of ndh-inputs (t0,ai is table1's), 4 of encoders, 2 of reward,
  // 7 of fixed-paths.
  const Plan& paper = planNamed("paper");
  EXPECT_EQ(paper.configurations.size(), 27u);
  EXPECT_EQ(std::set<std::string>(paper.configurations.begin(), paper.configurations.end()).size(), 27u);
  std::set<std::string> keys;
  for (const auto& c : configurations()) keys.insert(configurationKey(c.flags));
  EXPECT_EQ(keys.size(), configurations().size());  // no two configurations train the same thing
  for (const auto& p : plans())
    for (const auto& c : p.configurations) {
      EXPECT_NE(std::find(paper.configurations.begin(), paper.configurations.end(), c), paper.configurations.end())
          << c;
      configurationNamed(c);  // every name a plan lists exists
    }
  EXPECT_EQ(configurationKey(configurationNamed("mt-envag-vln0.1").flags),
            "env-loss=agnostic_task=vln+ndh_total-paths=2000_vln-fraction=0.1");
  EXPECT_EQ(configurationKey(configurationNamed("mt-envag-sep-t0aiqi").flags),
            "env-loss=agnostic_ndh-inputs=t0+ai+qi_separate-encoders_task=vln+ndh");
  std::set<int> decided;
  for (const auto& id : paper.claims) decided.insert(id);
  EXPECT_EQ(decided, (std::set<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  for (const auto& p : plans())
    for (int id : p.claims)
      for (const auto& c : claims())
        if (c.id == id)
          for (const auto& cmp : c.comparisons)
            for (const auto& name : {cmp.better, cmp.worse})
              EXPECT_NE(std::find(p.configurations.begin(), p.configurations.end(), name), p.configurations.end())
                  << p.name << " claim " << id << " needs " << name;
}

namespace {

// results.csv rows of the table1 plan: every configuration x seed x test house, VLN SR of
// 0.5 + 0.1 for the multitask agnostic one, with house and seed noise; NDH progress 4 m.
std::vector<ResultRow> table1Rows(int seeds, int houses) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 0.02);
  std::vector<ResultRow> rows;
  for (const auto& config : planNamed("table1").configurations)
    for (int s = 1; s <= seeds; ++s)
      for (const char* split : {"val_seen", "test"})
        for (const char* task : {"vln", "ndh"}) {
          for (int h = -1; h < houses; ++h) {
            ResultRow r;
            r.config = config, r.run = config + "-seed" + std::to_string(s), r.seed = s;
            r.split = split, r.task = task, r.agent = "agent", r.episodes = h < 0 ? 10 * houses : 10;
            r.house = h < 0 ? "*" : std::string(split) + "_" + std::to_string(h);
            const double sr = 0.5 + (config == "mt-envag" ? 0.1 : 0.0) + noise(rng);
            if (std::string(task) == "vln")
              r.metrics = {{"sr", sr}, {"spl", sr}};
            else
              r.metrics = {{"progress", 4 + 10 * noise(rng)}, {"sr", 0.5}};
            rows.push_back(r);
          }
        }
  return rows;
}

}  // namespace

TEST(AgentExperiment, ADocumentsMarkedTablesAreRecomputedFromTheResultsAlone) {
  const auto rows = table1Rows(3, 6);
  const std::string doc =
      "# Experiments\n\nProse stays.\n\n<!-- begin tables:table1 -->\nstale numbers\n<!-- end tables:table1 -->\n\n"
      "More prose.\n";
  const std::string once = renderMarkedTables(doc, rows, "EXPERIMENTS.md", "results.csv");
  EXPECT_EQ(once.find("stale numbers"), std::string::npos);
  EXPECT_NE(once.find("Prose stays."), std::string::npos);
  EXPECT_NE(once.find("More prose."), std::string::npos);
  EXPECT_NE(once.find("## `emnav experiment --plan table1`"), std::string::npos) << once;  // one level down
  EXPECT_NE(once.find("#### Claim 1:"), std::string::npos) << once;
  EXPECT_EQ(renderMarkedTables(once, rows, "EXPERIMENTS.md", "results.csv"), once);  // a fixed point
  EXPECT_EQ(errorOf([&] { renderMarkedTables("<!-- begin tables:table1 -->\n", rows, "E.md", "r.csv"); }),
            "E.md: '<!-- begin tables:table1 -->' without its end marker");
  EXPECT_EQ(errorOf([&] {
              renderMarkedTables("<!-- begin tables:nosuch -->\n<!-- end tables:nosuch -->", rows, "E.md", "r.csv");
            }),
            "E.md: tables of an unknown plan 'nosuch'");
}

TEST(AgentExperiment, AMissingHouseOrMetricIsAnErrorNamingItNotAZero) {
  auto rows = table1Rows(3, 6);
  // Seed 2 of ST-RCM VLN lost test house 3.
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const ResultRow& r) {
                              return r.config == "st-vln" && r.seed == 2 && r.split == "test" && r.task == "vln" &&
                                     r.house == "test_3";
                            }),
             rows.end());
  EXPECT_EQ(errorOf([&] { experimentTables(rows, planNamed("table1"), {"results.csv"}); }),
            "results.csv: configuration st-vln, test vln, seed 2: no row for house test_3");
  rows = table1Rows(3, 6);
  for (auto& r : rows)
    if (r.config == "mt" && r.seed == 1 && r.split == "test" && r.task == "ndh" && r.house == "test_0")
      r.metrics.erase("progress");
  EXPECT_EQ(errorOf([&] { experimentTables(rows, planNamed("table1"), {"results.csv"}); }),
            "results.csv: configuration mt, test ndh, seed 1, house test_0: no 'progress'");
}
