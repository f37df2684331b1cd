// `emnav bench train`: training throughput of the real actor + learner on synthetic inputs of
// realistic shapes, next to the time of one dense matrix product of the model's largest layer
// (the ceiling the step time is compared with). Plain header; the work is in train_bench.cpp.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace emnav::agent {

struct TrainBenchOptions {
  std::string preset = "small";
  int batch = 32;
  int iterations = 5;  // timed, after one warm-up
  int threads = 2;
  int workers = 1;  // TrainConfig::workers (data-parallel threads)
  int vln_tokens = 30, ndh_tokens = 80;
  int min_steps = 6, max_steps = 15;
  double teacher_fraction = 0.5;
  std::uint64_t seed = 1;
  std::string profile;  // non-empty: LibTorch's profiler over the timed iterations, a Chrome trace here
};

struct TrainBenchResult {
  std::string preset;
  int batch = 0, iterations = 0, threads = 0, workers = 1;
  double ms_per_iteration = 0, episodes_per_second = 0;
  double actor_ms = 0, learner_ms = 0;  // per iteration
  double steps_per_episode = 0;
  std::int64_t parameters = 0;
  // The ceiling: the largest layer as one dense product [m x k] * [k x n].
  std::string largest_layer;
  std::int64_t gemm_m = 0, gemm_k = 0, gemm_n = 0;
  double gemm_ms = 0, gemm_gflops = 0;
  // Multiply-adds of one iteration (actor forward + learner forward and ~2x for backward) at
  // the measured GEMM rate: what the iteration would cost if it were all dense products.
  // ideal_ms counts the language encoder too; decoder_ideal_ms is the count before
  // 2026-12-18, the decisions only, kept so that figures stay comparable.
  double ideal_ms = 0, decoder_ideal_ms = 0;
  double mean_tokens = 0;  // real tokens of the bench's instructions, on average
  std::string blas;
  nlohmann::json toJson() const;
};

TrainBenchResult benchTrain(const TrainBenchOptions& options);

// `emnav bench train --processes 1,2,3`: the asynchronous actor-learner (async_training.h) on
// loopback, one learner (this process, rank 0) and WORLD_SIZE-1 actor processes, on the same
// synthetic inputs (made alike in every process from the seed).
struct AsyncBenchResult {
  int processes = 0, actors = 0, iterations = 0;
  double episodes_per_second = 0;  // consumed by the learner
  double ms_per_iteration = 0;
  double learner_ms = 0;            // per update, computing (replay + forward + backward + step)
  double wait_ms = 0;               // per update, waiting for trajectories
  double learner_utilisation = 0;   // learner_ms / ms_per_iteration
  double actor_act_ms = 0;          // per batch shard, an actor's rollout
  double actor_wait_ms = 0;         // per batch shard, an actor's wait for parameters
  double policy_lag = 0;            // mean updates between acting and learning
  std::size_t parameter_bytes = 0;  // one parameter message
  double trajectory_bytes_per_episode = 0;
  nlohmann::json toJson() const;
};
struct JobEnvironment;
struct AsyncOptions;
// Rank 0: learns for one warm-up and options.iterations timed updates, then stops the actors.
AsyncBenchResult benchAsyncLearner(const TrainBenchOptions& options, const AsyncOptions& async,
                                   const JobEnvironment& env);
// Ranks >= 1: acts until the learner has finished.
void benchAsyncActor(const TrainBenchOptions& options, const AsyncOptions& async, const JobEnvironment& env);

}  // namespace emnav::agent
