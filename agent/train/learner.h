// The learner of the actor-learner split: recomputes the policy on a batch of trajectories and
// minimises behaviour cloning (teacher-forced trajectories) + REINFORCE with a value baseline
// (sampled trajectories, shaped rewards) + the environment classifier loss, with Adam.
#pragma once

#include "agent/formats/trajectory.h"
#include "agent/model/model.h"

#include <functional>
#include <memory>
#include <vector>

namespace emnav::agent {

class WorkerThreads;

struct LearnStats {
  double loss = 0, bc_loss = 0, sampled_bc_loss = 0, pg_loss = 0, value_loss = 0, env_loss = 0, entropy = 0;
  double env_accuracy = 0;  // how often the classifier names the house (chance = 1 / houses)
  int steps = 0;            // decisions in the batch
  // The clipped importance weights min(rho_bar, pi/mu) of the sampled steps: their sum and
  // count (1 each when the actor's policy is the learner's).
  double rho_sum = 0;
  int sampled_steps = 0;
};

class Learner {
 public:
  Learner(RcmModel model, const LearnerConfig& config);
  // Builds the loss graph without stepping (tests inspect gradients through it). `text`: the
  // batch's instructions as encode() gave them (with their graph), or null to encode them here.
  torch::Tensor loss(const std::vector<Trajectory>& batch, LearnStats* stats = nullptr,
                     const EncodedInstructions* text = nullptr);
  // The episodes' instructions through the model in training mode, as loss() encodes a batch
  // of trajectories of these episodes, in this order.
  EncodedInstructions encode(const std::vector<const Episode*>& episodes);
  LearnStats learn(const std::vector<Trajectory>& batch);  // one Adam step
  // The learning rate of the steps from now on: config().learningRateAt(iteration).
  void setIteration(std::int64_t iteration);
  // learn() without the step: zeroes and fills the gradients. With finetune_vision and
  // checkpoint_vision the CNN part is recomputed a batch's worth of viewpoints at a time (see
  // learner.cpp), so memory holds that much of the CNN's activations instead of the whole
  // trajectory's; the gradients equal loss().backward()'s.
  LearnStats backward(const std::vector<Trajectory>& batch, const EncodedInstructions* text = nullptr);
  // learn() after backward(): averages in the replicas' gradients (the other data-parallel
  // workers' learners, of the same configuration), clips the gradient norm and takes the
  // Adam step, fused (agent/train/adam_update.h); with `threads`, each pass split over all of them.
  void step(const std::vector<Learner*>& replicas = {}, WorkerThreads* threads = nullptr);
  RcmModel& model() { return model_; }
  torch::optim::Adam& optimizer() { return *optimizer_; }
  const LearnerConfig& config() const { return config_; }

 private:
  using ViewInputFn = std::function<ViewInputs(const ObservationBatch&)>;
  torch::Tensor lossWith(const std::vector<Trajectory>& batch, LearnStats* stats, const ViewInputFn& view_inputs,
                         const EncodedInstructions* text);
  RcmModel model_;
  LearnerConfig config_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
};

}  // namespace emnav::agent
