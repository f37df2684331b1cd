// A training run's best checkpoints (training_run.h), RUN/checkpoints/best_<task>.pt: per task
// the parameters whose evaluation on the selection split (val_unseen when the run evaluates it,
// else its last eval split) scored the highest selection metric, SPL for VLN and goal progress
// for NDH; a tie keeps the earlier. Plain header (no torch): the caller saves the parameters.
#pragma once

#include "agent/formats/env_interface.h"
#include "agent/run/run_dir.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

// The value a best checkpoint is chosen by: SPL for VLN, goal progress for NDH.
double selectionMetric(Task t, const nlohmann::json& metrics);

class BestCheckpoints {
 public:
  // `dir` outlives this.
  BestCheckpoints(const std::vector<std::string>& eval_splits, const RunDir& dir);

  const std::string& split() const { return split_; }
  // A resumed run: the evaluations logged up to its checkpoint (metrics.jsonl lines; those of
  // other splits are skipped), and the best files among them that exist.
  void restore(const std::vector<nlohmann::json>& metrics_lines);
  // A new evaluation of `task` on `split`; when it is that task's best so far on split(),
  // save(file) writes the checkpoint there.
  void consider(const std::string& split, Task task, const nlohmann::json& metrics,
                const std::function<void(const std::filesystem::path&)>& save);
  const std::map<std::string, std::filesystem::path>& files() const { return files_; }  // by task name

 private:
  bool improves(const std::string& task, double value) const;

  std::string split_;
  const RunDir& dir_;
  std::map<std::string, double> values_;
  std::map<std::string, std::filesystem::path> files_;
};

}  // namespace emnav::agent
