// What a training run or an evaluation of one reads, loaded and checked against each other
// before anything is written: the houses (the train split's give the environment classifier's
// labels), one task file per task and split, the graphs of their scans and the view features
// of every viewpoint (with the views' images when the CNN is fine-tuned). Train NDH episodes
// use spec.ndh_supervision's paths, evaluation the planner's. Every environment the world makes
// can record the viewpoints its episodes visit (the leaderboard format's trajectories).
#pragma once

#include "agent/formats/run_spec.h"
#include "agent/formats/task_episodes.h"
#include "agent/train/graph_environment.h"
#include "agent/train/trainer.h"
#include "sim/tasks/task.h"
#include "sim/tasks/task_predictions.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace emnav::agent {

// One task file's tasks, stored at [offset, offset + tasks.size()) of the world's GraphTaskSet.
struct Slice {
  Task task = Task::kVln;
  std::string split;
  std::filesystem::path file;
  std::vector<sim::Task> tasks;
  std::int64_t offset = 0;
  std::vector<Episode> episodes;
};

// The viewpoints each episode visits, filled while `enabled` by the environments the world
// makes, from one thread per worker.
struct Recorder {
  bool enabled = false;
  std::mutex mutex;
  std::map<std::int64_t, std::vector<sim::TrajectoryStep>> paths;  // by Episode::key
};

struct RunWorld {
  std::vector<std::string> train_houses;
  std::map<std::string, int> house_ids;
  std::vector<Slice> train;  // one per task of the run (train split)
  std::vector<Slice> eval;   // split x task
  std::shared_ptr<GraphTaskSet> set = std::make_shared<GraphTaskSet>();
  sim::GraphMap graphs;
  std::shared_ptr<Recorder> recorder = std::make_shared<Recorder>();

  // Environments over `set` that report to `recorder`.
  Trainer::EnvFactory factory() const;
};

// The run's tasks, in its order ("vln", "ndh" -> Task).
std::vector<Task> runTasks(const RunSpec& spec);
// How the agent reads the run's texts.
TextOptions textOptions(const RunSpec& spec);
// TASKS/R2R_<split>.json or TASKS/NDH_<split>.json.
std::filesystem::path taskFilePath(const std::filesystem::path& tasks_dir, Task task, const std::string& split);

// Loads the train split (with_train) and eval_splits of every task of the run, and any other
// task file (rollouts: its kind decides the task, its stem names the split), with their graphs
// and features. Throws emnav::Error naming the file on the first missing or inconsistent input.
RunWorld loadWorld(const RunSpec& spec, bool with_train, const std::vector<std::string>& eval_splits,
                   const std::vector<std::filesystem::path>& task_files = {});

}  // namespace emnav::agent
