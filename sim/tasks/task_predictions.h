// Agent outputs in the R2R leaderboard format:
//   [{"instr_id": "<path_id>_<k>", "trajectory": [[viewpoint, heading, elevation], ...]}]
// CVDN's NDH code writes {"inst_idx": N, "trajectory": ...} instead; both keys are read, and
// an integer instr_id is accepted. The trajectory starts at the episode's start viewpoint
// and may repeat a viewpoint while the agent turns in place.
#pragma once

#include "sim/tasks/task.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::sim {

struct TrajectoryStep {
  std::string viewpoint;
  double heading = 0.0;
  double elevation = 0.0;
};

struct Prediction {
  std::string instr_id;
  std::vector<TrajectoryStep> trajectory;
};

// Throws emnav::Error naming the file, entry and field for malformed entries, an empty
// trajectory, or a repeated id.
std::vector<Prediction> parsePredictions(const nlohmann::json& doc, const std::string& file);
std::vector<Prediction> readPredictions(const std::filesystem::path& file);
// NDH predictions are written with CVDN's integer "inst_idx" key, VLN with "instr_id".
nlohmann::json predictionsToJson(const std::vector<Prediction>& preds, TaskKind kind);
void writePredictions(const std::filesystem::path& file, const std::vector<Prediction>& preds, TaskKind kind);

}  // namespace emnav::sim
