// A training run on disk (`emnav train`, `emnav evaluate`, and a stage of `emnav demo`):
// tasks + graphs + features in, RUN/ out:
//   RUN/config.json             the RunSpec used (resume and evaluate read it)
//   RUN/checkpoints/last.pt     every checkpoint_every iterations (atomic; optimizer + RNGs)
//   RUN/checkpoints/best_vln.pt best val_unseen SPL (VLN), best_ndh.pt best goal progress (NDH)
//   RUN/metrics.jsonl           one line per evaluation: iteration, split, task, metrics
//   RUN/train.jsonl             one line per logged iteration: losses, episodes/s
//   RUN/predictions/<split>_<task>_<iteration>.json   R2R leaderboard format
// Plain header: tools/ includes it.
#pragma once

#include "agent/config.h"
#include "sim/metrics_eval.h"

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
  std::vector<std::string> task_names = {"vln", "ndh"};  // --tasks
  std::string ndh_inputs = "all";  // t0 | t0,ai | t0,ai,qi | all
  double vln_fraction = -1;        // with total_paths > 0: the fixed-size mixture study
  int total_paths = 0;
  int iterations = 2000;
  int eval_every = 200, checkpoint_every = 100, log_every = 10;
  std::vector<std::string> eval_splits = {"val_seen", "val_unseen"};
  int max_tokens = 160;            // instruction / dialog cap
  int vocab_min_count = 5;
  bool progress = true;
};
nlohmann::json toJson(const RunSpec& s);
RunSpec runSpecFromJson(const nlohmann::json& j, const std::string& where);

struct RunSummary {
  std::int64_t iterations = 0;
  double seconds = 0;
  std::map<std::string, std::filesystem::path> best;   // task -> best checkpoint
  nlohmann::json last_metrics;                         // split -> task -> metrics of the last evaluation
};

// Trains into run_dir (created; with resume, continues from RUN/checkpoints/last.pt and the
// RUN/config.json there, which must match `spec`'s inputs). Throws emnav::Error on bad input.
RunSummary trainRun(const RunSpec& spec, const std::filesystem::path& run_dir, bool resume = false);

struct RunEvaluation {
  std::map<std::string, sim::EvalReport> reports;            // by task name ("vln", "ndh")
  std::map<std::string, std::filesystem::path> predictions;  // by task name
};

// Greedy decoding of a checkpoint ("best" = best_<task>.pt per task, "last", or a file path)
// on one split's tasks; writes RUN/eval/<split>_<checkpoint>/{<task>_predictions.json,
// metrics.json}.
RunEvaluation evaluateRun(const std::filesystem::path& run_dir, const std::string& split = "val_unseen",
                          const std::string& checkpoint = "best", bool progress = true);

}  // namespace emnav::agent
