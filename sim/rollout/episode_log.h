// What a rollout records about one episode, and its episode.json form:
//   {"id", "task": "vln"|"ndh", "scan", "policy", "instruction", ["target", "dialog":
//    [{nav_idx, role, message}]], "start", "start_heading", "reference_path", "goal_region",
//    "continuous", "steps": [{"step", "viewpoint", "heading", "elevation", "position": [x,y,z],
//    "action": "forward"|"turn"|"jump"|"stop", "next_viewpoint", "chosen" (index into
//    ["stop"] + candidates; -1 for turn/jump), "candidates": [{"viewpoint", "rel_heading",
//    "rel_elevation", "distance"}], ["probabilities": [p(stop), then one per candidate in
//    that order]], ["collided", "blocked", "swept": [[x,y,z], ...]], "image", "panorama",
//    ["depth", "semantic"]}],
//    "metrics": {the per-episode entry of `emnav eval`'s report}}
#pragma once

#include "sim/nav/nav_graph.h"
#include "sim/tasks/task.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace emnav::sim {

struct Candidate {
  int node = -1;
  std::string viewpoint;
  float rel_heading = 0, rel_elevation = 0, distance = 0;
};

struct StepLog {
  int step = 0;
  int node = -1;
  std::string viewpoint;
  double heading = 0, elevation = 0;
  Vec3 position = Vec3::Zero();  // camera position (continuous: where the body really is)
  std::string action;            // forward | turn | jump (not adjacent) | stop
  std::string next_viewpoint;
  int chosen = -1;                    // 0 = stop, k = candidates[k - 1]; -1 turn / jump
  std::vector<Candidate> candidates;  // the node's neighbours, nearest the view centre first
  std::vector<float> probabilities;
  bool collided = false, blocked = false;        // continuous mode, this step's move
  std::vector<Vec3> swept;                       // continuous mode, this step's move
  std::string image, panorama, depth, semantic;  // file names in the episode folder
};

struct EpisodeLog {
  std::string policy;
  bool continuous = false;
  std::vector<StepLog> steps;
  nlohmann::json metrics = nlohmann::json::object();
};

nlohmann::json episodeToJson(const Task& task, const EpisodeLog& log);

}  // namespace emnav::sim
