// What an actor emits and a learner consumes (IMPALA/VALAN split): plain data, no torch, so
// that it can later be serialised between processes.
#pragma once

#include "agent/formats/env_interface.h"

#include <vector>

namespace emnav::agent {

enum class ActMode : std::uint8_t {
  kTeacher,  // take the demonstrated action (behaviour cloning)
  kSample,   // sample from the policy (REINFORCE)
  kGreedy,   // argmax (evaluation)
};

struct TrajectoryStep {
  Observation observation;
  int action = 0;            // the action taken
  float behaviour_logp = 0;  // log-probability of `action` under the actor's policy
  float reward = 0;
  // Greedy steps only: the policy's probability of each of the observation's candidates.
  std::vector<float> probabilities;
};

struct Trajectory {
  Episode episode;
  ActMode mode = ActMode::kTeacher;
  std::vector<TrajectoryStep> steps;  // the last one is the stop (or the step cap)
  bool stopped = false;               // ended by the stop action, not by the step cap
  float total_reward = 0;
};

}  // namespace emnav::agent
