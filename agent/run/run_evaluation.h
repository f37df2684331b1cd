// Decoding a trained run's checkpoint (`emnav evaluate`, `emnav rollout --run`, the demo's
// report): on one of its own splits, on another `emnav gen-tasks` folder (zero-shot), or on any
// task file. Every input is checked before anything is written.
#pragma once

#include "agent/formats/run_spec.h"
#include "sim/eval/metrics_eval.h"
#include "sim/tasks/policy_episode.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

struct RunEvaluation {
  std::map<std::string, sim::EvalReport> reports;            // by task name ("vln", "ndh")
  std::map<std::string, std::filesystem::path> predictions;  // by task name
  std::map<std::string, std::filesystem::path> checkpoints;  // by task name: the file decoded
  std::map<std::string, std::int64_t> iterations;            // by task name: that checkpoint's iteration
};

// Episodes that are not the run's own (`emnav evaluate --tasks DIR --features FILE`): another
// `emnav gen-tasks` folder (R2R_/NDH_<split>.json, graphs/) and the view features of its
// houses, which must come from the run's CNN (`emnav features --vision`: when the file names
// its CNN by hash and the run's features folder holds vision.pt, the two must agree). The
// run's own houses still give the environment classifier's labels. Empty: the run's own.
struct EvalInputs {
  std::filesystem::path tasks, features;
};
// RUN/config.json's spec with `in` in place of its task folder and feature file.
RunSpec evaluationSpec(const std::filesystem::path& run_dir, const EvalInputs& in = {});

// Greedy decoding of a checkpoint ("best" = best_<task>.pt per task, "selected" = best.pt for
// every task, "last", or a file path)
// on one split's tasks; writes OUT/{<task>_predictions.json, metrics.json} atomically, OUT =
// out_dir, or RUN/eval/<split>_<checkpoint> when empty. Every input is checked before anything
// is written: a task file, graph or viewpoint's features missing throws emnav::Error naming
// the file. Words the run's vocabulary lacks read as <unk>.
RunEvaluation evaluateRun(const std::filesystem::path& run_dir, const std::string& split = "val_unseen",
                          const std::string& checkpoint = "best", bool progress = true, const EvalInputs& inputs = {},
                          const std::filesystem::path& out_dir = {});

// Greedy decoding of a checkpoint ("best" / "selected" / "last" / FILE as in evaluateRun) on any R2R or
// NDH task file whose scans are in the run's TASKS/graphs and feature file: leaderboard
// predictions in task order, each with the policy's action probabilities at every step
// (`emnav rollout --run RUN`). Writes nothing.
std::vector<sim::PolicyEpisode> decodeTaskFile(const std::filesystem::path& run_dir,
                                               const std::filesystem::path& task_file,
                                               const std::string& checkpoint = "best");

}  // namespace emnav::agent
