#include "agent/run/best_checkpoints.h"

#include <algorithm>

namespace fs = std::filesystem;

namespace emnav::agent {

double selectionMetric(Task t, const nlohmann::json& metrics) {
  return metrics.value(t == Task::kVln ? "spl" : "progress", 0.0);
}

BestCheckpoints::BestCheckpoints(const std::vector<std::string>& eval_splits, const RunDir& dir)
    : split_(std::find(eval_splits.begin(), eval_splits.end(), "val_unseen") != eval_splits.end() ? "val_unseen"
             : eval_splits.empty()                                                                ? ""
                                                                                                  : eval_splits.back()),
      dir_(dir) {}

bool BestCheckpoints::improves(const std::string& task, double value) const {
  const auto it = values_.find(task);
  return it == values_.end() || value > it->second;
}

void BestCheckpoints::restore(const std::vector<nlohmann::json>& metrics_lines) {
  for (const auto& l : metrics_lines) {
    if (l.value("split", "") != split_) continue;
    const std::string task = l.value("task", "");
    const double v = selectionMetric(parseTask(task), l.at("metrics"));
    if (improves(task, v)) values_[task] = v;
  }
  std::error_code ec;
  for (const auto& [task, v] : values_)
    if (fs::exists(dir_.bestCheckpoint(task), ec)) files_[task] = dir_.bestCheckpoint(task);
}

void BestCheckpoints::consider(const std::string& split, Task task, const nlohmann::json& metrics,
                               const std::function<void(const fs::path&)>& save) {
  if (split != split_) return;
  const std::string name = taskName(task);
  const double v = selectionMetric(task, metrics);
  if (!improves(name, v)) return;
  values_[name] = v;
  save(dir_.bestCheckpoint(name));
  files_[name] = dir_.bestCheckpoint(name);
}

}  // namespace emnav::agent
