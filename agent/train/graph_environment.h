// The real environment adapter: discrete navigation on a sim::NavGraph (MatterSim style) for
// sim::Task episodes (VLN or NDH), with view features from a FeatureFile (and, optionally, the
// views' images from a ViewImages file for --finetune-vision). Fills the agent's
// plain Observation: 36 views (feature + orientation relative to the agent's heading), stop
// (stay) + navigable neighbours sorted by angular distance, the teacher action and the
// shaped reward (VLN: reduction of the distance to the goal, NDH: to the nearest goal-region
// node, or to the reference path's end with ndh_reward_location; +1 for stopping within
// success_distance).
#pragma once

#include "agent/formats/env_interface.h"
#include "agent/formats/feature_file.h"
#include "agent/formats/view_images.h"
#include "agent/formats/vocabulary.h"
#include "sim/nav/nav_graph.h"
#include "sim/tasks/task.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace emnav::agent {

struct GraphTaskSet {
  std::map<std::string, std::shared_ptr<const sim::NavGraph>> graphs;  // by scan
  std::vector<sim::Task> tasks;                                        // Episode::key indexes these
  std::shared_ptr<const FeatureFile> features;
  // Optional, for --finetune-vision: observations then also carry the viewpoint's 36 images.
  std::shared_ptr<const ViewImages> images;
  double success_distance = 3.0;
  // NDH's shaped reward (and its stop bonus) by the distance to the reference path's last
  // viewpoint, the exact spot the supervision ends at (CVDN's original reward), instead of to
  // the nearest viewpoint of the goal room (`--ndh-reward location|room`).
  bool ndh_reward_location = false;
  int featureDim() const { return features->dim() + 4; }
};

class GraphEnvironment : public Environment {
 public:
  explicit GraphEnvironment(std::shared_ptr<const GraphTaskSet> set);
  Observation reset(const Episode& episode) override;
  StepResult step(int action) override;
  // Viewpoints visited so far (start first), for predictions and metrics.
  const std::vector<int>& visited() const { return visited_; }
  const sim::NavGraph& graph() const { return *graph_; }
  double distanceToGoal() const { return goalDistance(node_); }

 private:
  Observation observe();
  double goalDistance(int node) const;
  std::shared_ptr<const GraphTaskSet> set_;
  const sim::Task* task_ = nullptr;
  std::shared_ptr<const sim::NavGraph> graph_;
  std::vector<int> path_, goals_, visited_;
  std::vector<int> candidates_;  // node per candidate, [0] = current (stop)
  int node_ = 0;
  float heading_ = 0;
};

// One agent Episode per task: tokens from the task text (capped at max_tokens, 0 = no cap),
// house = house_ids[scan] (throws emnav::Error for a scan not listed).
std::vector<Episode> episodesFromTasks(const std::vector<sim::Task>& tasks, const Vocabulary& vocab,
                                       const std::map<std::string, int>& house_ids, int max_tokens);

}  // namespace emnav::agent
