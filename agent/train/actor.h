// The actor of the actor-learner split (DESIGN.md): owns a model of the policy, runs a batch of
// episodes in lock-step against Environments (teacher-forced, sampled or greedy) and emits
// plain Trajectories. It reads the learner's parameters, after pull(), and never writes them.
#pragma once

#include "agent/formats/trajectory.h"
#include "agent/model/model.h"

#include <random>
#include <string>
#include <vector>

namespace emnav::agent {

class Actor {
 public:
  Actor(const ModelConfig& config, std::uint64_t seed);
  // Acts with the learner's parameters from now on: its model reads them in place
  // (shareParameters), so the learner's later steps reach it too. Across processes the
  // learner's parameters are a copy (Trainer::setParameters).
  void pull(RcmModel& learner_model);
  // envs[b] runs episodes[b] with modes[b]; at most max_steps decisions each. `text`: the
  // episodes' instructions already encoded with this policy's parameters (Trainer::iterate
  // shares the learner's encoding), or null to encode them here.
  std::vector<Trajectory> run(const std::vector<Environment*>& envs, const std::vector<Episode>& episodes,
                              const std::vector<ActMode>& modes, int max_steps,
                              const EncodedInstructions* text = nullptr);
  RcmModel& model() { return model_; }
  std::string rngState() const;
  void setRngState(const std::string& state);
  void seed(std::uint64_t s) { rng_.seed(s); }

 private:
  RcmModel model_;
  std::mt19937_64 rng_;
};

}  // namespace emnav::agent
