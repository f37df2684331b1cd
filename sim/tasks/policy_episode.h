// What a policy produced for one episode: its trajectory in the R2R leaderboard form and,
// optionally, its action distribution at every step. A trained agent's decoding (agent/run)
// produces it and a rollout (sim/rollout) draws it, so it lives below both.
#pragma once

#include "sim/tasks/task_predictions.h"

#include <map>
#include <string>
#include <vector>

namespace emnav::sim {

// A policy's action distribution at one step: stop, and each neighbour it could move to,
// keyed by viewpoint id so that a policy need not know the order a rollout lists them in.
struct ActionProbabilities {
  float stop = 0;
  std::map<std::string, float> moves;
};

struct PolicyEpisode {
  Prediction prediction;
  // Optional, one per trajectory step (the last one: the decision to stop). Empty: none given.
  std::vector<ActionProbabilities> probabilities;
};

}  // namespace emnav::sim
