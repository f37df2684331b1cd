// A trained run as a rollout policy (`emnav rollout --run RUN`): the run's checkpoint greedily
// decodes every episode of the task file once, when the policy is made; act() then replays
// that trajectory, with the policy's action probabilities at every step. Plain header (no
// torch): tools/ includes it.
#pragma once

#include "sim/rollout/rollout.h"

#include <filesystem>
#include <memory>
#include <string>

namespace emnav::agent {

// checkpoint: "best" (best_<task>.pt), "last" or a file, as evaluateRun takes it. Throws
// emnav::Error naming the file for a run, task file or checkpoint that does not fit.
std::unique_ptr<sim::RolloutPolicy> makeRunPolicy(const std::filesystem::path& run_dir,
                                                  const std::filesystem::path& task_file,
                                                  const std::string& checkpoint = "best");

}  // namespace emnav::agent
