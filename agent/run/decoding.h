// Greedy decoding of one slice of a run's world with a trainer's current parameters: the
// leaderboard predictions (the viewpoints each episode visited, recorded by the world's
// environments), their evaluation and, if asked, the policy's distribution at every step.
#pragma once

#include "agent/run/run_world.h"
#include "agent/train/trainer.h"
#include "sim/eval/metrics_eval.h"
#include "sim/tasks/policy_episode.h"

#include <string>
#include <vector>

namespace emnav::agent {

struct Decoded {
  sim::EvalReport report;
  std::vector<sim::Prediction> predictions;
  std::vector<std::vector<sim::ActionProbabilities>> probabilities;  // per prediction, per step; if asked
};

// `label` names the predictions in the report; `with_probabilities` also keeps the policy's
// distribution at every step (rollout logs; the evaluations during training do not need it).
Decoded decode(Trainer& trainer, RunWorld& world, const Slice& slice, const std::string& label,
               bool with_probabilities = false);

inline sim::TaskKind kindOf(Task t) { return t == Task::kVln ? sim::TaskKind::kVLN : sim::TaskKind::kNDH; }

}  // namespace emnav::agent
