#include "agent/run/selected_checkpoint.h"

#include "assets/core/atomic_file.h"

namespace fs = std::filesystem;

namespace emnav::agent {

double SelectionCriterion::normalised(const std::string& task, const nlohmann::json& metrics) const {
  if (task == "vln") return metrics.value("spl", 0.0);
  const double p = metrics.value("progress", 0.0);
  return shortest_ndh_progress > 0 ? p / shortest_ndh_progress : p;
}

std::optional<double> SelectionCriterion::score(const std::map<std::string, nlohmann::json>& by_task) const {
  if (tasks.empty()) return std::nullopt;
  double sum = 0;
  for (const auto& t : tasks) {
    const auto it = by_task.find(t);
    if (it == by_task.end()) return std::nullopt;
    sum += normalised(t, it->second);
  }
  return sum / double(tasks.size());
}

nlohmann::json SelectionCriterion::toJson() const {
  return {{"tasks", tasks},
          {"shortest_ndh_progress", shortest_ndh_progress},
          {"score", "mean over tasks of VLN SPL and NDH progress / shortest_ndh_progress"}};
}

SelectedCheckpoint::SelectedCheckpoint(SelectionCriterion criterion, std::string split, const RunDir& dir)
    : criterion_(std::move(criterion)), split_(std::move(split)), dir_(dir) {}

void SelectedCheckpoint::restore(const std::vector<nlohmann::json>& metrics_lines) {
  std::map<std::int64_t, std::map<std::string, nlohmann::json>> by_iteration;
  for (const auto& l : metrics_lines)
    if (l.value("split", "") == split_)
      by_iteration[l.value("iteration", std::int64_t(0))][l.value("task", "")] = l.at("metrics");
  for (const auto& [it, by_task] : by_iteration)  // ascending: a tie keeps the earlier
    if (const auto s = criterion_.score(by_task); s && improves(*s)) iteration_ = it, score_ = *s;
}

void SelectedCheckpoint::consider(const std::string& split, std::int64_t iteration,
                                  const std::map<std::string, nlohmann::json>& by_task,
                                  const std::function<void(const fs::path&)>& save) {
  if (split != split_) return;
  const auto s = criterion_.score(by_task);
  if (!s || !improves(*s)) return;
  iteration_ = iteration, score_ = *s;
  save(dir_.selectedCheckpoint());
  nlohmann::json values = nlohmann::json::object();
  for (const auto& t : criterion_.tasks) values[t] = criterion_.normalised(t, by_task.at(t));
  writeJsonAtomic(dir_.selectionFile(), {{"iteration", iteration},
                                         {"split", split_},
                                         {"score", *s},
                                         {"normalised", values},
                                         {"criterion", criterion_.toJson()}});
}

}  // namespace emnav::agent
