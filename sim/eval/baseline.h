// Reference agents that need no learning, in the R2R leaderboard format:
//   stop      stays at the start (trajectory = [start]);
//   shortest  walks the shortest path to the goal (VLN: the path's end; NDH: the nearest
//             viewpoint of the goal region, the upper bound of goal progress), turning to
//             face each next viewpoint first;
//   reference walks the episode's reference path and stops at its end (VLN: the instruction's
//             path; NDH: the oracle's planner path, which the answer describes: the progress an
//             agent that follows what it was told reaches, at most 5 edges of the way), turning
//             to face each next viewpoint first;
//   random    R2R's RandomAgent: turn right a random number (0-11) of 30-degree steps, then
//             go "forward" up to 5 times (the navigable neighbour nearest the view centre,
//             within the horizontal field of view); when nothing is in view, turn right
//             again; at most 30 actions. Heading stays fixed while moving, as in MatterSim.
// Deterministic for a seed: episode i uses its own generator seeded from (seed, i).
#pragma once

#include "sim/tasks/task.h"
#include "sim/tasks/task_predictions.h"

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::sim {

enum class Baseline { kStop, kShortest, kReference, kRandom };
Baseline parseBaseline(const std::string& name);  // "stop" | "shortest" | "reference" | "random"
const char* baselineName(Baseline b);

struct BaselineConfig {
  std::uint64_t seed = 1;
  double vfov = M_PI / 3.0;  // MatterSim's R2R camera: 640x480, 60 degrees vertical
  double aspect = 640.0 / 480.0;
  int forward_steps = 5;
  int max_actions = 30;
};

Prediction runBaseline(Baseline b, const Task& task, const NavGraph& g, std::size_t episode_index,
                       const BaselineConfig& cfg = {});
// One prediction per task; throws emnav::Error naming the scan when a graph is missing.
std::vector<Prediction> runBaseline(Baseline b, const std::vector<Task>& tasks, const GraphMap& graphs,
                                    const BaselineConfig& cfg = {});

}  // namespace emnav::sim
