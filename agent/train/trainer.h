// The training loop in one process: an Actor fills a batch (part teacher-forced, part sampled),
// the Learner updates, the actor pulls the new parameters. With TrainConfig::workers > 1 each
// worker thread runs a shard of the batch on its own actor and learner replica, and the
// learner steps on the mean of their gradients. With a ProcessGroup (issue #20's synchronous
// mode) process r of N runs worker r only, and the mean is taken over the processes
// (all-reduced): N processes train exactly as `workers = N` in one (the same shards, actor
// seeds and gradient mean), each holding the same parameters after every step. Plain header
// (pimpl) so that tools/ never compile torch headers.
#pragma once

#include "agent/formats/config.h"
#include "agent/formats/training_messages.h"
#include "agent/formats/trajectory.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace emnav::agent {

class ProcessGroup;

struct IterationStats {
  std::int64_t iteration = 0;  // after this update
  double loss = 0, bc_loss = 0, sampled_bc_loss = 0, pg_loss = 0, value_loss = 0, env_loss = 0, env_accuracy = 0,
         entropy = 0;
  double mean_reward = 0;  // of the sampled trajectories
  double mean_rho = 1;     // the learner's clipped importance weight min(rho_bar, pi/mu), mean over sampled steps
  double policy_lag = 0;   // updates between the policy that acted and the learner's (asynchronous mode)
  int episodes = 0, steps = 0;
  double actor_seconds = 0, learner_seconds = 0;
  // Asynchronous mode, means over the update's messages: an actor's time waiting for
  // parameters before its batch, and running it.
  double actor_wait_seconds = 0, actor_act_seconds = 0;
};

class Trainer {
 public:
  using EnvFactory = std::function<std::unique_ptr<Environment>()>;
  // Seeds torch and the samplers from config.seed, then builds the model. `train` is the pool
  // episodes are drawn from (shuffled per epoch, so each batch mixes the tasks in the pool).
  // With `group`, config.workers must equal its size, and the constructor, iterate(), load()
  // and shareState() are collective: every process makes them, in the same order.
  Trainer(const TrainConfig& config, std::vector<Episode> train, EnvFactory make_env,
          std::shared_ptr<ProcessGroup> group = nullptr);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  IterationStats iterate();

  // The asynchronous actor-learner's halves (issue #20, async_training.h). An actor process
  // runs worker `w` only: act() draws the next batch, as iterate() does, and returns the
  // trajectories of its local workers' shards without learning. A learner process steps on
  // trajectories that came from elsewhere: learnOn() is iterate()'s update on `batch`
  // (policy_lag is reported as given).
  // After restrictToWorker(), act() seeds the worker's sampling from its seed and the batch's
  // index, so that a batch is a function of that index and the parameters alone, and
  // seekBatch(n) makes the next act() draw the sampler's batch n: a restarted actor process
  // acts exactly as the one it replaces would have.
  void restrictToWorker(int w);
  void seekBatch(std::int64_t n);
  std::vector<Trajectory> act();
  IterationStats learnOn(const std::vector<Trajectory>& batch, double policy_lag);
  // The learner's parameters (tensors by name, version = iteration()), and their inverse:
  // throws emnav::Error naming `source` when a name or shape is not this model's.
  ParameterMessage parameterMessage() const;
  void setParameters(const ParameterMessage& m, const std::string& source);
  // The episode pool, as given to the constructor (its ids fingerprint the pool).
  const std::vector<Episode>& pool() const;
  // Runs the current policy on `episodes`, in as few chunks as the workers and a chunk's
  // largest size (128 episodes) allow: the results do not depend on thread timing.
  std::vector<Trajectory> rollout(const std::vector<Episode>& episodes, ActMode mode);

  // With a group, rank 0 alone writes, and the other processes' actor RNG states in the file
  // are those of the last shareState() (after load(), the loaded ones).
  void save(const std::filesystem::path& path);
  // Collective with a group (a no-op without): gathers every process's actor RNG state for
  // the saves that follow. Call it on every process after an iteration that saves.
  void shareState();
  void load(const std::filesystem::path& path);            // resumes exactly: parameters, Adam, RNGs, sampler
  void loadParameters(const std::filesystem::path& path);  // evaluation only
  std::int64_t iteration() const;

  const TrainConfig& config() const;
  std::int64_t numParameters() const;
  // name -> flattened values, for tests and parameter dumps.
  std::vector<std::pair<std::string, std::vector<float>>> parameters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace emnav::agent
