// `emnav experiment`'s statistics on their own (agent/experiment/bootstrap.h, experiment_tables.h,
// experiment_plan.h): on synthetic replicates with a known difference, the 95 % house-and-seed
// bootstrap interval covers the truth 90-99 % of the time; a cell is the mean ± sample standard
// deviation over seeds with the per-seed values; verdicts follow the interval's side of 0; the
// same settings name the same run folder whatever their order.
#include "agent/experiment/bootstrap.h"
#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_tables.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace emnav::agent;

namespace {

// Two strategies scored on the same H houses (a house effect shared by both: paired), S seeds
// each (a seed effect per run) and episode noise per house; the truth is mu_a - mu_b.
std::vector<ContrastTerm> syntheticContrast(std::mt19937_64& rng, double mu_a, double mu_b, int S, int H) {
  std::normal_distribution<double> house(0, 0.10), seed(0, 0.02), noise(0, 0.05);
  std::uniform_int_distribution<int> episodes(4, 16);
  std::vector<double> house_effect(H), n(H);
  for (int h = 0; h < H; ++h) house_effect[h] = house(rng), n[h] = episodes(rng);
  std::vector<ContrastTerm> terms;
  for (int arm = 0; arm < 2; ++arm) {
    ContrastTerm t;
    t.weight = arm == 0 ? 1 : -1, t.house_group = 0, t.seed_group = arm, t.episodes = n;
    for (int s = 0; s < S; ++s) {
      const double e = seed(rng);
      std::vector<double> row(H);
      // A house's mean over n episodes: the episode noise shrinks by sqrt(n).
      for (int h = 0; h < H; ++h)
        row[h] = (arm == 0 ? mu_a : mu_b) + house_effect[h] + e + noise(rng) / std::sqrt(n[h]) * 3;
      t.values.push_back(row);
    }
    terms.push_back(t);
  }
  return terms;
}

}  // namespace

TEST(AgentExperiment, BootstrapIntervalCoversAKnownDifference90To99PercentOfTheTime) {
  std::mt19937_64 rng(19);
  const double truth = 0.05;
  int covered = 0;
  const int trials = 400;
  for (int i = 0; i < trials; ++i) {
    const auto terms = syntheticContrast(rng, 0.55, 0.55 - truth, 3, 30);
    const BootstrapInterval ci = bootstrapContrast(terms, 400, std::uint64_t(i + 1));
    EXPECT_LE(ci.lo, ci.estimate);
    EXPECT_GE(ci.hi, ci.estimate);
    covered += ci.lo <= truth && truth <= ci.hi;
  }
  const double rate = double(covered) / trials;
  EXPECT_GE(rate, 0.90) << rate;
  EXPECT_LE(rate, 0.99) << rate;
  std::printf("coverage of the 95 %% interval: %.3f\n", rate);
}

TEST(AgentExperiment, TheEstimateIsTheDifferenceOfEpisodeWeightedMeansAndVerdictsFollowTheInterval) {
  ContrastTerm a{1, {{1.0, 0.0}, {0.5, 0.0}}, {3, 1}, 0, 0}, b{-1, {{0.25, 0.25}}, {3, 1}, 0, 1};
  // a: seeds 0.75 and 0.375 -> 0.5625; b: 0.25.
  const BootstrapInterval ci = bootstrapContrast({a, b}, 500, 1);
  EXPECT_DOUBLE_EQ(ci.estimate, 0.3125);
  EXPECT_EQ(verdict({0.2, 0.1, 0.3}), "holds");
  EXPECT_EQ(verdict({-0.2, -0.3, -0.1}), "reversed");
  EXPECT_EQ(verdict({0.2, -0.1, 0.3}), "not resolved at this size");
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
