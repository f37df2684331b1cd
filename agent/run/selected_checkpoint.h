// One agent = one checkpoint (issue #19): RUN/checkpoints/best.pt holds the parameters of the
// evaluation on the selection split (BestCheckpoints' split: val_unseen when the run evaluates
// it) with the highest selection score, and `emnav evaluate --checkpoint selected` decodes every
// task from it. The score is the mean over the run's tasks of each task's value normalised to
// 0..1: VLN SPL as it is, NDH goal progress divided by the shortest-path agent's progress on the
// same episodes (the most any agent can make; 1 = as far as the shortest path). A single-task
// run's score is that task's value; a tie keeps the earlier evaluation. RUN/checkpoints/best.json
// records the chosen iteration, its score and the criterion. best_vln.pt / best_ndh.pt
// (best_checkpoints.h) are kept beside it, unchanged. Plain header (no torch): the caller saves.
#pragma once

#include "agent/run/run_dir.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace emnav::agent {

struct SelectionCriterion {
  std::vector<std::string> tasks;    // the run's tasks ("vln", "ndh")
  double shortest_ndh_progress = 0;  // the shortest agent's NDH progress on the selection split (m)

  // A task's value in 0..1 (NDH: unnormalised when the shortest agent makes no progress).
  double normalised(const std::string& task, const nlohmann::json& metrics) const;
  // The mean over `tasks`; none when a task's metrics are missing from `by_task`.
  std::optional<double> score(const std::map<std::string, nlohmann::json>& by_task) const;
  nlohmann::json toJson() const;
};

class SelectedCheckpoint {
 public:
  // `dir` outlives this; `split` is the selection split (BestCheckpoints::split()).
  SelectedCheckpoint(SelectionCriterion criterion, std::string split, const RunDir& dir);

  // A resumed run: the evaluations logged up to its checkpoint (metrics.jsonl lines, grouped by
  // iteration; other splits skipped). The selection is known even when best.pt is missing.
  void restore(const std::vector<nlohmann::json>& metrics_lines);
  // One evaluation at `iteration`: every task's metrics on `split`. When it is the best so far
  // on the selection split, save(file) writes best.pt and best.json is rewritten.
  void consider(const std::string& split, std::int64_t iteration, const std::map<std::string, nlohmann::json>& by_task,
                const std::function<void(const std::filesystem::path&)>& save);

  std::int64_t iteration() const { return iteration_; }  // -1: none yet
  double score() const { return score_; }
  const SelectionCriterion& criterion() const { return criterion_; }

 private:
  bool improves(double s) const { return iteration_ < 0 || s > score_; }

  SelectionCriterion criterion_;
  std::string split_;
  const RunDir& dir_;
  std::int64_t iteration_ = -1;
  double score_ = 0;
};

}  // namespace emnav::agent
