// The asynchronous actor-learner (issue #20, `emnav train --distributed async`), VALAN's split
// across processes: rank 0 learns, ranks 1..N-1 act. An actor runs worker rank-1's shard of
// each batch the sampler draws (its own houses, features and simulators) with the newest
// parameters it has, and sends the finished trajectories with their behaviour
// log-probabilities (training_messages.h, through async_channel.h). The learner takes what
// arrives until it has a batch, replays each trajectory in its own environment for the
// observations, corrects for the policy lag with V-trace and steps; it publishes its
// parameters every publish_every updates. An actor that dies leaves the learner training on
// the others' trajectories; a restarted one rejoins its queue.
#pragma once

#include "agent/distributed/async_channel.h"
#include "agent/train/trainer.h"

#include <chrono>
#include <memory>
#include <unordered_map>
#include <vector>

namespace emnav::agent {

class AsyncLearner {
 public:
  // Starts the channel and publishes the trainer's parameters (its iteration is the version).
  AsyncLearner(const JobEnvironment& env, const AsyncOptions& options, Trainer& trainer, Trainer::EnvFactory make_env,
               std::chrono::seconds timeout);
  // One update on the next batch of the actors' trajectories. actor_seconds: the time spent
  // waiting for them; actor_wait_seconds: the actors' mean wait for parameters.
  IterationStats iterate();
  // Tells the actors to stop (after the last iteration).
  void finish();
  // Traffic so far (emnav bench train --processes): trajectory bytes and episodes received,
  // and the size of one parameter message.
  std::size_t bytesReceived() const { return bytes_received_; }
  std::size_t episodesReceived() const { return episodes_received_; }
  std::size_t parameterBytes() const { return parameter_bytes_; }

 private:
  std::vector<std::pair<int, std::string>> collect();
  void publish();
  const AsyncOptions options_;
  const std::chrono::seconds timeout_;
  Trainer& trainer_;
  Trainer::EnvFactory make_env_;
  LearnerChannel channel_;
  std::vector<std::unique_ptr<Environment>> envs_;  // replays, one per batch slot
  std::uint64_t fingerprint_ = 0;
  int next_actor_ = 1;        // where collect()'s round starts (fairness)
  std::vector<bool> silent_;  // by rank: reported silent, not heard since
  std::size_t bytes_received_ = 0, episodes_received_ = 0, parameter_bytes_ = 0;
};

// An actor's whole life: from connecting to the learner until it has finished. `trainer` runs
// worker env.rank-1 only (restrictToWorker).
void runActor(const JobEnvironment& env, const AsyncOptions& options, Trainer& trainer, std::chrono::seconds timeout);

}  // namespace emnav::agent
