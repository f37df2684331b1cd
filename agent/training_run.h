// A training run on disk (`emnav train`, `emnav evaluate`, and a stage of `emnav demo`):
// tasks + graphs + features in, RUN/ out:
//   RUN/config.json             the RunSpec used (resume and evaluate read it)
//   RUN/checkpoints/last.pt     every checkpoint_every iterations (atomic; optimizer + RNGs)
//   RUN/checkpoints/best_vln.pt best val_unseen SPL (VLN), best_ndh.pt best goal progress (NDH)
//   RUN/checkpoints/best.pt     the run's one checkpoint for every task: best val_unseen mean of
//                               VLN SPL and NDH progress / shortest's (selected_checkpoint.h);
//                               best.json its iteration and score
//   RUN/metrics.jsonl           one line per evaluation: iteration, split, task, metrics
//   RUN/train.jsonl             one line per logged iteration: losses, episodes/s
//   RUN/predictions/<split>_<task>_<iteration>.json   R2R leaderboard format
//   RUN/vocab.json              the vocabulary (union over the run's tasks, train text only)
//   RUN/run_info.json           BLAS, GLIBC_TUNABLES, train houses, episode counts, parameters
// Train NDH episodes use CVDN's trusted path (the navigator's path when it reached the goal,
// else the planner's: mixed supervision); evaluation scores NDH against the planner path and
// the goal region. Evaluations run every eval_every iterations and at the end, then last.pt is
// written (every checkpoint_every and at the end); a resumed run drops log lines after its
// checkpoint, so that the logs equal an uninterrupted run's. trainRun composes run_dir.h (the
// folder, its logs, resuming), training_pool.h (the episodes trained on) and
// best_checkpoints.h. Plain header: tools/ includes it.
#pragma once

#include "agent/job_environment.h"
#include "agent/run_spec.h"
#include "agent/task_episodes.h"
#include "sim/eval/metrics_eval.h"
#include "sim/rollout/rollout.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

struct RunSummary {
  std::int64_t iterations = 0;
  std::int64_t resumed_from = -1;  // the iteration of the checkpoint resumed from (-1: a new run)
  double seconds = 0;
  std::map<std::string, std::filesystem::path> best;  // task -> best checkpoint
  std::filesystem::path selected;                     // best.pt (empty: no evaluation)
  std::int64_t selected_iteration = -1;
  nlohmann::json last_metrics;  // split -> task -> metrics of the last evaluation
};

// Trains into run_dir (created; with resume, continues from RUN/checkpoints/last.pt and the
// RUN/config.json there, which must match `spec` except iterations, eval_every,
// checkpoint_every, log_every, progress and threads). Throws emnav::Error naming the file on
// bad input, before anything is written; a run_dir that already holds a run without `resume`
// is an error. Model sizes the data decide (vocab_size, feature_dim, num_houses) are filled in
// and stored in RUN/config.json.
// With `job` (issue #20's synchronous mode, `emnav train --distributed sync`): this process is
// one of job->world_size, each running one worker (spec.train.workers must equal world_size),
// the gradients all-reduced; rank 0 alone writes RUN/ and evaluates, the others follow its
// iterations. The processes read the same inputs (a shared or copied folder) and, to resume,
// the same RUN/checkpoints/last.pt.
// With an asynchronous job (`--distributed async`, async_training.h), rank 0 learns and writes
// RUN/ (spec.train.workers = WORLD_SIZE - 1 actors, V-trace on), the other ranks act and return
// an empty summary when the learner has finished.
RunSummary trainRun(const RunSpec& spec, const std::filesystem::path& run_dir, bool resume = false,
                    const DistributedJob* job = nullptr);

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

// RUN/config.json (throws emnav::Error naming it when RUN is not a training run).
RunSpec readRunSpec(const std::filesystem::path& run_dir);
// The task file of a run's task ("vln" -> R2R_<split>.json, "ndh" -> NDH_<split>.json).
std::filesystem::path runTaskFile(const RunSpec& spec, const std::string& task, const std::string& split);
// The random (R2R's, seeded) and shortest-path reference agents on one split of the run's
// tasks, scored as evaluateRun scores the agent: task -> {"random", "shortest"} -> report.
std::map<std::string, std::map<std::string, sim::EvalReport>> evaluateBaselines(const RunSpec& spec,
                                                                                const std::string& split,
                                                                                std::uint64_t seed = 1);

}  // namespace emnav::agent
