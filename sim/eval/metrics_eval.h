// Scores a prediction file against a task file, as the official R2R / CVDN evaluators do:
// every episode needs a prediction (unless allow_missing), each trajectory must start at the
// episode's start, and every viewpoint must be a node of the episode's graph. A prediction
// for an unknown episode or a viewpoint not in the graph is an error naming the prediction
// file, the entry and the field.
#pragma once

#include "sim/eval/metrics.h"
#include "sim/tasks/task.h"
#include "sim/tasks/task_predictions.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::sim {

struct EvalReport {
  std::string split;  // task file name, for the table
  TaskKind kind = TaskKind::kVLN;
  std::vector<EpisodeScore> episodes;  // in task order
  MetricsSummary mean;
  int missing = 0;  // tasks without a prediction (allow_missing)
};

EvalReport evaluatePredictions(const std::vector<Task>& tasks, const GraphMap& graphs,
                               const std::vector<Prediction>& preds, const std::string& pred_file,
                               const MetricsConfig& cfg = {}, bool allow_missing = false);

// {"episodes": N, "pl":..., "ne":..., "sr":..., "osr":..., "spl":..., "cls":..., "ndtw":...,
//  "sdtw":..., ["progress":...], "per_episode": [{"instr_id", "scan", ...}]}
nlohmann::json reportToJson(const EvalReport& r, bool per_episode = true);
std::string formatTable(const std::vector<std::pair<std::string, EvalReport>>& rows);
// The same columns as a Markdown table, the `labels` columns first (e.g. split, task, agent):
// one header line, one separator line, then one line per row (so tables concatenate by rows).
std::string formatMarkdownTable(const std::vector<std::string>& labels,
                                const std::vector<std::pair<std::vector<std::string>, EvalReport>>& rows);

}  // namespace emnav::sim
