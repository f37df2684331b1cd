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

#include "agent/formats/job_environment.h"
#include "agent/formats/run_spec.h"
#include "agent/formats/task_episodes.h"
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

}  // namespace emnav::agent
