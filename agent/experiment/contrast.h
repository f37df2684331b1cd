// A 95 % interval for a difference between training strategies, over the two sources of
// variation an experiment samples: the seeds (each configuration's runs) and the evaluation
// houses (a few tens, drawn from the generated world), with their interaction. The estimand is
// the difference on new seeds and new houses of the same world.
//
// A contrast is a weighted sum of terms, each one (configuration, split, task, metric) as a
// [seed][house] table of the house's mean over its episodes; e.g. "A beats B on test" = A - B,
// and "A shrinks the seen-unseen gap" = (B_seen - B_test) - (A_seen - A_test). Terms of one seed
// group share their seeds (one configuration's runs), terms of one house group their houses (one
// split, scored for every configuration: paired). The estimate weighs houses by their episodes.
// Its variance is the sum of
//   - per seed group, the sample variance over seeds of the group's per-seed contrast, over the
//     number of seeds (it holds the seed effect and, averaged over the houses, the seed x house
//     interaction and the episode noise);
//   - per house group, the variance of the episode-weighted mean of the per-house contrasts:
//     their weighted sample variance minus what the seed x house interaction adds to it (each
//     term's two-way residual mean square over its seeds, already counted above), at least 0,
//     times the sum of the squared house weights;
// and the interval is the estimate ± a Student t quantile at Satterthwaite's degrees of freedom
// for that sum (seeds - 1 per seed group, houses - 1 per house group), the small-sample
// correction that 3 or 5 seeds need: a normal quantile would cover far less than 95 % when seeds
// dominate. With one seed in a group the seed variance is unknown and the interval unbounded.
// tests/test_agent_experiment.cpp checks coverage and width by simulation. Plain code.
#pragma once

#include <string>
#include <vector>

namespace emnav::agent {

struct ContrastTerm {
  double weight = 1;                        // +1 / -1
  std::vector<std::vector<double>> values;  // [seed][house]: the house's mean over its episodes
  std::vector<double> episodes;             // [house]: the houses' episode counts (their weights)
  int house_group = 0, seed_group = 0;
};

struct ContrastInterval {
  double estimate = 0, lo = 0, hi = 0;  // the contrast and its 95 % interval
  double standard_error = 0, degrees_of_freedom = 0;
};

// Terms in one house group must have the same houses, terms in one seed group the same seeds;
// every term at least one seed and one house with episodes (EMNAV_CHECK otherwise: the caller
// selects the data). `level` is the interval's coverage.
ContrastInterval contrastInterval(const std::vector<ContrastTerm>& terms, double level = 0.95);

// One comparison: "holds" when its interval lies above 0, "reversed" below, else "not resolved".
std::string comparisonVerdict(const ContrastInterval& ci);
// A claim of several comparisons: "holds" when every one holds, "reversed" when every one is
// reversed, "mixed" when at least one holds and one is reversed, else "not resolved".
std::string claimVerdict(const std::vector<std::string>& comparison_verdicts);

}  // namespace emnav::agent
