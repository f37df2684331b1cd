// tables.md of `emnav experiment` (issue #19), computed from results.csv's rows alone (so that
// a test can recompute it): each of the plan's tables laid out like the paper's, every cell the
// mean ± standard deviation over seeds with the per-seed values, the reference agents below,
// the paper's figures beside; then each claim of the plan with, per comparison, the difference
// of means, a 95 % interval for new seeds on new houses (contrast.h) and the verdict "holds",
// "reversed" or "not resolved", and the claim's verdict ("mixed" when its comparisons disagree).
// SR and SPL are shown in %, NDH progress in m. A row that a claim's configuration lacks (a
// house of a seed, a metric) is an emnav::Error naming `source` and the row. Plain header.
#pragma once

#include "agent/experiment/contrast.h"
#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_results.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace emnav::agent {

struct TablesOptions {
  std::string source = "results.csv";  // what errors name
};

// One (configuration, split, task, metric) over seeds: the per-seed values of the "*" rows, by seed.
std::vector<std::pair<int, double>> seedValues(const std::vector<ResultRow>& rows, const std::string& config,
                                               const std::string& split, const std::string& task,
                                               const std::string& metric);
// The cell text: "55.3 ± 2.1 (54.0, 56.1, 55.8)" (sample standard deviation; "not yet run").
std::string formatCell(const std::vector<std::pair<int, double>>& values, const std::string& metric);

// A comparison's contrast and interval ("better beats worse" positive); none when a
// configuration has no rows yet.
std::optional<ContrastInterval> compare(const std::vector<ResultRow>& rows, const Comparison& c,
                                        const TablesOptions& o);

std::string experimentTables(const std::vector<ResultRow>& rows, const Plan& plan, const TablesOptions& o = {});

}  // namespace emnav::agent
