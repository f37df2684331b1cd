// A 95 % interval for a difference of means between training strategies, from a bootstrap that
// resamples both sources of variation the experiment has: the evaluation houses (there are only
// a few tens, so resampling episodes alone would be overconfident) and the seeds. A contrast is
// a weighted sum of terms, each the episode-weighted mean of one (configuration, split, task,
// metric) over its seeds and houses; e.g. "A beats B on test" = A - B, and "A shrinks the
// seen-unseen gap" = (B_seen - B_test) - (A_seen - A_test). Terms with the same house group
// draw the same houses (the same episodes are scored for every configuration: paired), terms
// with the same seed group the same seeds (one configuration's runs). Each draw is inflated by
// sqrt(n / (n - 1)) around its mean, so that the bootstrap variance of a mean of n draws is
// the usual unbiased one rather than (n - 1) / n of it (with 3 seeds, two thirds); a replicate
// is the mean plus the drawn seeds' and the drawn houses' deviations from it. Plain code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::agent {

struct ContrastTerm {
  double weight = 1;                        // +1 / -1
  std::vector<std::vector<double>> values;  // [seed][house]: the house's mean over its episodes
  std::vector<double> episodes;             // [house]: the houses' episode counts (their weights)
  int house_group = 0, seed_group = 0;
};

struct BootstrapInterval {
  double estimate = 0, lo = 0, hi = 0;  // the contrast on the data, and its 2.5 / 97.5 percentiles
};

// `replicates` resamples; deterministic for a seed. Terms in one house group must have the same
// number of houses, terms in one seed group the same number of seeds; a term needs at least one
// seed and one house with episodes (EMNAV_CHECK otherwise: the caller selects the data).
BootstrapInterval bootstrapContrast(const std::vector<ContrastTerm>& terms, int replicates = 2000,
                                    std::uint64_t seed = 1);

// "holds" when the interval lies above 0, "reversed" when below, else "not resolved at this size".
std::string verdict(const BootstrapInterval& ci);

}  // namespace emnav::agent
