// Headless rollouts that leave image logs (`emnav rollout`). A policy gives each episode's
// trajectory in the R2R leaderboard form (viewpoint, heading, elevation per step; optionally
// action probabilities); the rollout replays it on the nav graph (or, continuous, with the
// capsule agent of sim/continuous_agent.h), renders what the agent saw and writes, per
// episode, OUT/episodes/<id>/:
//   step_NNN.png        the agent's view with the candidate directions (chosen one
//                       highlighted) next to the top-down map, width + height x height
//   pano_NNN.png        the 12 horizon views (30 degrees apart, heading 0 first) at the step,
//                       the view the agent faces framed; depth_NNN.png (16-bit, 0.25 mm) and
//                       semantic_NNN.png (object ids colour-coded) with those outputs
//   map.png             the final top-down map, larger
//   rollout.gif         the step images animated
//   episode.json        text, per-step viewpoint/heading/action/candidates (/probabilities),
//                       and the metrics as `emnav eval` computes them (sim/metrics_eval.h)
//   index.html          the episode page (text, slider over the steps)
// and OUT/index.html (a sortable table of all episodes), OUT/metrics.json (the eval report
// of the episodes rolled out), OUT/config.json. The whole folder is written under a
// temporary name and renamed at the end; all input errors are raised before anything is
// written.
#pragma once

#include "sim/eval/baseline.h"
#include "sim/eval/metrics_eval.h"
#include "sim/tasks/policy_episode.h"
#include "sim/tasks/task.h"
#include "sim/tasks/task_predictions.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace emnav::sim {

// The seam between rollouts and whatever decides the actions: a baseline, a predictions file,
// later a trained agent. Immutable; act() is called from several threads.
class RolloutPolicy {
 public:
  virtual ~RolloutPolicy() = default;
  virtual std::string name() const = 0;
  // `index`: the task's index in its task file (baselines seed from it, as `emnav eval` does).
  virtual PolicyEpisode act(const Task& task, const NavGraph& g, std::size_t index) const = 0;
  // Whether the policy has an episode for this task (predictions files may cover a subset).
  virtual bool covers(const Task&) const { return true; }
};

std::unique_ptr<RolloutPolicy> makeBaselinePolicy(Baseline b, const BaselineConfig& cfg);
// Throws emnav::Error naming the file and entry for a prediction whose episode is not in
// `tasks` (checked here, before any rollout).
std::unique_ptr<RolloutPolicy> makePredictionsPolicy(const std::filesystem::path& file, const std::vector<Task>& tasks);

struct RolloutConfig {
  int width = 320, height = 240;  // the agent's view; step images are (width + height) x height
  float vfov = float(M_PI) / 3.0f;
  int map_size = 640;  // map.png is map_size x map_size
  bool continuous = false;
  bool depth = false, semantic = false;  // extra panorama strips
  bool gif = true;
  int threads = 0;                // episode workers (0 = all cores)
  float continuous_step = 0.25f;  // metres per forward call in continuous mode
  MetricsConfig metrics;
  bool progress = true;
};

struct RolloutInput {
  std::filesystem::path houses;  // house folders (house.glb [+ plan.png, house.json])
  std::filesystem::path graphs;  // optional: <scan>_connectivity.json folder
  std::filesystem::path tasks;   // R2R or NDH file
  NdhPath ndh_path = NdhPath::kPlanner;
  int episodes = 0;              // first N selected (0 = all)
  std::vector<std::string> ids;  // or these ids (in this order)
};

struct RolloutSummary {
  int episodes = 0, steps = 0;
  double seconds = 0;  // wall time of the rollouts (rendering and writing)
  EvalReport report;
};

// Where a scan's graph is read from: GRAPHS/<scan>_connectivity.json, HOUSES/<scan>/,
// HOUSES/graphs/, then TASKS_DIR/graphs/ (`emnav gen-tasks` writes its graphs there). Throws
// emnav::Error listing the places looked at.
std::filesystem::path findConnectivity(const RolloutInput& in, const std::string& scan);

// Runs and writes everything to `out` (replaced). `write_config(tmp_dir)` is called before
// the folder is renamed into place (the CLI writes its config.json there); without it a
// config.json with the rollout's own settings is written.
RolloutSummary runRollouts(const RolloutInput& in, const RolloutPolicy& policy, const RolloutConfig& cfg,
                           const std::filesystem::path& out,
                           const std::function<void(const std::filesystem::path&)>& write_config = {});

// A folder name for an episode id (anything but [A-Za-z0-9_.-] becomes '_').
std::string episodeFolder(const std::string& id);

}  // namespace emnav::sim
