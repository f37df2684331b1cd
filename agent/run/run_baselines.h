// The reference agents on a run's own tasks, scored as the agent is (`emnav evaluate` prints
// them beside it; the one-checkpoint criterion normalises NDH progress by the shortest agent's).
#pragma once

#include "agent/formats/run_spec.h"
#include "sim/eval/metrics_eval.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace emnav::agent {

// The task file of a run's task ("vln" -> R2R_<split>.json, "ndh" -> NDH_<split>.json).
std::filesystem::path runTaskFile(const RunSpec& spec, const std::string& task, const std::string& split);
// The random (R2R's, seeded), shortest-path and reference-path agents (sim/eval/baseline.h) on
// one split of the run's tasks, scored as evaluateRun scores the agent:
// task -> {"random", "shortest", "reference"} -> report.
std::map<std::string, std::map<std::string, sim::EvalReport>> evaluateBaselines(const RunSpec& spec,
                                                                                const std::string& split,
                                                                                std::uint64_t seed = 1);

}  // namespace emnav::agent
