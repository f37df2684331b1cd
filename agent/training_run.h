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

#include "agent/config.h"
#include "agent/task_episodes.h"
#include "sim/eval/metrics_eval.h"
#include "sim/rollout/rollout.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

struct RunSpec {
  std::filesystem::path houses;    // `emnav gen-houses` output (houses.json: house ids, splits)
  std::filesystem::path tasks;     // `emnav gen-tasks` output: R2R_/NDH_<split>.json, graphs/
  std::filesystem::path features;  // feature_file.h
  // --finetune-vision: the CNN (vision.pt) trained end to end from the view images instead
  // of the cached features.
  bool finetune_vision = false;
  std::filesystem::path vision_model, view_images;
  TrainConfig train;
  std::vector<std::string> task_names = {"vln", "ndh"};  // --task
  std::string ndh_inputs = "all";                        // t0 | t0,ai | t0,ai,qi | all
  // Train NDH reference paths: "trusted" (CVDN's: the player path when it passed the end of the
  // planner's 5-edge segment, else that segment) or "goal" (to the goal room, sim/task.h
  // useGoalRoomPaths). Evaluation always scores against the planner path and the goal room.
  std::string ndh_supervision = "trusted";
  // NDH's reward: "room" (distance to the nearest goal-room viewpoint) or "location" (to the
  // reference path's end, GraphTaskSet::ndh_reward_location).
  std::string ndh_reward = "room";
  // The agent reads the dialog turns newest first (agent/task_episodes.h TextOptions).
  bool ndh_newest_first = false;
  double vln_fraction = -1;  // with total_paths > 0: the fixed-size mixture study
  int total_paths = 0;
  int iterations = 2000;
  int eval_every = 200, checkpoint_every = 100, log_every = 10;
  std::vector<std::string> eval_splits = {"val_seen", "val_unseen"};
  int max_tokens = 160;  // instruction / dialog cap
  int vocab_min_count = 5;
  bool progress = true;
};

// RunSpec's fields, once (config_fields.h): JSON key, and the `emnav train` flag where it has
// one. The flags' names are those of `emnav train`; a few differ from the keys (--task,
// --vision, --images) because --tasks is the task folder.
template <class V>
void visitFields(V& v, RunSpec& s) {
  v("houses", s.houses,
    Flag("--houses", "`emnav gen-houses` folder (houses.json: splits; train houses = classifier labels)").noDefault());
  v("tasks", s.tasks, Flag("--tasks", "`emnav gen-tasks` folder: R2R_/NDH_<split>.json and graphs/").noDefault());
  v("features", s.features,
    Flag("--features", "view feature file (agent/feature_file.h, `emnav features`)").noDefault());
  v("finetune_vision", s.finetune_vision, Flag("--finetune-vision", "train the view CNN end to end with the policy"));
  v("vision_model", s.vision_model, Flag("--vision", "--finetune-vision: the pre-trained CNN (vision.pt)").noDefault());
  v("view_images", s.view_images, Flag("--images", "--finetune-vision: the view images file").noDefault());
  v.object("train", s.train);
  v("task_names", s.task_names,
    Flag("--task",
         "tasks trained on: vln, ndh or vln,ndh (the issue's --tasks; renamed because --tasks is the task "
         "folder)")
        .choices({"vln", "ndh", "vln,ndh", "ndh,vln"}));
  v("ndh_inputs", s.ndh_inputs,
    Flag("--ndh-inputs",
         "dialog parts the agent reads: t0 (target), t0,ai (+ last answer), t0,ai,qi (+ last question), all")
        .choices(ndhInputsNames()));
  v("ndh_supervision", s.ndh_supervision,
    Flag("--ndh-supervision",
         "train NDH reference: trusted (CVDN: the planner's segment of at most 5 edges, or the "
         "player's path past it) or goal (the player's path when it ends in the goal room, else "
         "the shortest path there)")
        .choices({"trusted", "goal"}));
  v("ndh_reward", s.ndh_reward,
    Flag("--ndh-reward",
         "NDH's shaped reward: room (distance to the goal room's nearest viewpoint) or location (to the "
         "end of the reference path, the exact spot its supervision ends at)")
        .choices({"room", "location"}));
  v("ndh_newest_first", s.ndh_newest_first,
    Flag("--ndh-newest-first",
         "read the dialog turns newest first, so the latest answer follows the target whatever "
         "the dialog's length"));
  v("vln_fraction", s.vln_fraction,
    Flag("--vln-fraction", "fixed-size mixture: this part of --total-paths is VLN").noDefault());
  v("total_paths", s.total_paths,
    Flag("--total-paths", "fixed-size mixture: training episodes in all (0 = every episode)"));
  v("iterations", s.iterations, Flag("--iterations", "training iterations (batches)"));
  v("eval_every", s.eval_every,
    Flag("--eval-every", "greedy evaluation on the eval splits every N iterations and at the end (0 = never)"));
  v("checkpoint_every", s.checkpoint_every,
    Flag("--checkpoint-every", "write checkpoints/last.pt every N iterations (and at the end)"));
  v("log_every", s.log_every, Flag("--log-every", "append to train.jsonl every N iterations"));
  v("eval_splits", s.eval_splits,
    Flag("--eval-splits", "splits evaluated during training (best checkpoints: val_unseen)"));
  v("max_tokens", s.max_tokens,
    Flag("--max-tokens", "instruction / dialog tokens kept (NDH keeps the target and the newest turns)"));
  v("vocab_min_count", s.vocab_min_count);
  v("progress", s.progress);
}

nlohmann::json toJson(const RunSpec& s);
RunSpec runSpecFromJson(const nlohmann::json& j, const std::string& where);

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
RunSummary trainRun(const RunSpec& spec, const std::filesystem::path& run_dir, bool resume = false);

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
