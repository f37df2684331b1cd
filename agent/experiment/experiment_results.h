// results.csv of `emnav experiment` (issue #19): one row per run x split x task x agent with
// every metric, over all the split's episodes (house "*") and per evaluation house (what the
// bootstrap of experiment_tables.h resamples). The reference agents (random, shortest) have rows
// of their own, without a configuration. Columns, in order: config, run, seed, split, task,
// agent, house, episodes, iteration (the checkpoint's; -1 for reference agents), then the
// metrics of sim/eval/metrics.h (pl, ne, oracle_error, sr, osr, spl, cls, ndtw, sdtw, progress;
// progress empty for VLN). Plain header (no torch).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

struct ResultRow {
  std::string config, run;  // configuration name and run folder name ("" for reference agents)
  int seed = 0;
  std::string split, task, agent;  // agent | random | shortest
  std::string house = "*";         // "*": every episode of the split
  int episodes = 0;
  std::int64_t iteration = -1;
  std::map<std::string, double> metrics;  // by column name; absent = empty cell
};

const std::vector<std::string>& resultMetricColumns();

// The rows of one evaluation: `report` as sim::reportToJson(report, true) writes it (means and
// per_episode with scans); `base` gives the labels. The "*" row first, then one per house (by
// scan), each the mean of that house's episodes.
std::vector<ResultRow> resultRows(const nlohmann::json& report, const ResultRow& base);

std::string resultsToCsv(const std::vector<ResultRow>& rows);
// Throws emnav::Error naming `where` and the line on a malformed row or header.
std::vector<ResultRow> resultsFromCsv(const std::string& text, const std::string& where);

}  // namespace emnav::agent
