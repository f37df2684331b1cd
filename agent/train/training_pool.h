// The episodes a training run learns from (training_run.h): every train episode of its tasks,
// or with total_paths > 0 the fixed-size VLN/NDH mixture (`--vln-fraction F --total-paths N`):
// round(F * N) VLN episodes and the rest NDH, each task's drawn without replacement from its
// train file (task_episodes.h, seeded by the run's seed and the task) and kept in file order,
// VLN first. Plain header (no torch).
#pragma once

#include "agent/formats/env_interface.h"
#include "agent/formats/run_spec.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::agent {

// One task's train episodes, as read from `file` (named in errors).
struct TrainEpisodes {
  Task task = Task::kVln;
  std::string file;
  const std::vector<Episode>* episodes = nullptr;
};

// `train` in the run's task order. Throws emnav::Error when the mixture asks for more episodes
// than a file has, for a task the run does not train on, or when nothing is selected.
std::vector<Episode> trainingPool(const std::vector<TrainEpisodes>& train, const RunSpec& spec);

// {"vln": n, "ndh": m}: the pool's episodes per task (RUN/run_info.json "training_pool").
nlohmann::json poolCounts(const std::vector<Episode>& pool);

}  // namespace emnav::agent
