#include "agent/trainer.h"

#include "agent/actor.h"
#include "agent/checkpoint.h"
#include "agent/learner.h"
#include "agent/process_group.h"
#include "agent/replicas.h"
#include "agent/runtime.h"
#include "agent/worker_threads.h"
#include "assets/core/error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace emnav::agent {

// One data-parallel worker: an actor with its own RNG and environments, and (except worker 0,
// which uses the trainer's learner) a learner replica that only computes gradients.
struct Worker {
  std::unique_ptr<Actor> actor;
  std::unique_ptr<Learner> replica;
  std::vector<std::unique_ptr<Environment>> envs;
};

struct Trainer::Impl {
  TrainConfig config;
  std::vector<Episode> pool;
  EnvFactory make_env;
  std::shared_ptr<ProcessGroup> group;  // null: one process
  std::vector<std::string> shared_rng;  // with a group: every worker's actor RNG, by shareState()
  std::unique_ptr<Learner> learner;
  std::vector<Worker> workers;
  std::int64_t iteration = 0;
  // Sampler: epoch e visits the pool in the order shuffled by (seed, e); state = (e, cursor).
  std::int64_t epoch = 0, cursor = 0;
  std::vector<std::size_t> order;

  void shuffle() {
    order.resize(pool.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::mt19937_64 rng(config.seed * 0x9E3779B97F4A7C15ull + std::uint64_t(epoch));
    std::shuffle(order.begin(), order.end(), rng);
  }

  std::vector<Episode> nextBatch() {
    std::vector<Episode> batch;
    while (int(batch.size()) < config.batch_size) {
      if (cursor >= std::int64_t(order.size())) {
        ++epoch;
        cursor = 0;
        shuffle();
      }
      batch.push_back(pool[order[cursor++]]);
    }
    return batch;
  }

  Learner& learnerOf(std::size_t w) { return w == 0 ? *learner : *workers[w].replica; }

  // Environments are made here, on the calling thread, before any worker runs.
  std::vector<Environment*> environments(std::size_t w, std::size_t n) {
    auto& envs = workers[w].envs;
    while (envs.size() < n) envs.push_back(make_env());
    std::vector<Environment*> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(envs[i].get());
    return out;
  }

  void pullAll() {
    for (auto& wk : workers) {
      wk.actor->pull(learner->model());
      if (wk.replica) copyParameters(learner->model(), wk.replica->model());
    }
  }

  static std::string rngKey(std::size_t w) { return w == 0 ? "actor_rng" : "actor_rng_" + std::to_string(w); }

  // The workers this process runs: all of them, or its rank's alone.
  std::vector<std::size_t> localWorkers() const {
    if (group) return {std::size_t(group->rank())};
    std::vector<std::size_t> all(workers.size());
    std::iota(all.begin(), all.end(), std::size_t(0));
    return all;
  }

  // The master's gradient := the mean over the processes of worker rank's, as averageGradients
  // takes it over replicas: a parameter no worker's batch reached keeps an undefined gradient
  // (Adam skips it), one that some reached counts zero where it was not.
  void allreduceGradients() {
    const int n = group->size();
    auto mine = learnerOf(std::size_t(group->rank())).model()->parameters();
    auto master = learner->model()->parameters();
    std::vector<torch::Tensor> bufs;
    auto defined = torch::zeros({std::int64_t(mine.size())});
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const auto& g = mine[i].grad();
      bufs.push_back(g.defined() ? g.detach().clone() : torch::zeros_like(mine[i]));
      if (g.defined()) defined[std::int64_t(i)] = 1.0f;
    }
    bufs.push_back(defined);
    group->allreduceSum(bufs);
    for (std::size_t i = 0; i < master.size(); ++i)
      if (bufs.back()[std::int64_t(i)].item<float>() > 0) master[i].mutable_grad() = bufs[i].div_(double(n));
  }

  CheckpointMeta meta() const {
    CheckpointMeta m;
    m.iteration = iteration;
    std::vector<std::string> rng = shared_rng;
    if (!group)
      for (const auto& wk : workers) rng.push_back(wk.actor->rngState());
    if (rng.size() != workers.size()) throw std::logic_error("Trainer::save with a group needs shareState() first");
    for (std::size_t w = 0; w < workers.size(); ++w) m.strings[rngKey(w)] = rng[w];
    m.strings["sampler"] = std::to_string(epoch) + " " + std::to_string(cursor);
    m.strings["config"] = toJson(config).dump();
    return m;
  }
};

Trainer::Trainer(const TrainConfig& config, std::vector<Episode> train, EnvFactory make_env,
                 std::shared_ptr<ProcessGroup> group)
    : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.config = config;
  m.group = std::move(group);
  if (m.group && m.group->size() != config.workers)
    throw Error("train", "workers (" + std::to_string(config.workers) + ") must equal the job's processes (" +
                             std::to_string(m.group->size()) + ")");
  m.pool = std::move(train);
  m.make_env = std::move(make_env);
  if (m.pool.empty()) throw Error("train", "no training episodes");
  if (config.workers < 1 || config.workers > config.batch_size)
    throw Error("train", "workers must be between 1 and the batch size");
  torch::set_num_threads(std::max(1, config.threads));
  torch::manual_seed(config.seed);
  // Construction order fixes torch's RNG draws: the learner, then worker 0's actor, as with
  // one worker, then the other workers.
  m.learner = std::make_unique<Learner>(RcmModel(config.model), config.learner);
  m.workers.resize(std::size_t(config.workers));
  const std::uint64_t actor_seed = config.seed ^ 0xA5A5A5A5ull;
  for (std::size_t w = 0; w < m.workers.size(); ++w) {
    m.workers[w].actor = std::make_unique<Actor>(config.model, actor_seed + w * 0x9E3779B97F4A7C15ull);
    if (w > 0) m.workers[w].replica = std::make_unique<Learner>(RcmModel(config.model), config.learner);
  }
  m.pullAll();
  m.shuffle();
}

Trainer::~Trainer() = default;

IterationStats Trainer::iterate() {
  auto& m = *impl_;
  auto batch = m.nextBatch();
  const int B = int(batch.size());
  const std::size_t W = m.workers.size();
  // Worker w takes a contiguous shard, each with its own teacher-forced part, so every shard
  // weighs BC and REINFORCE as the whole batch does.
  std::vector<std::vector<Episode>> shards(W);
  std::vector<std::vector<ActMode>> modes(W);
  std::vector<std::vector<Environment*>> envs(W);
  for (std::size_t w = 0; w < W; ++w) {
    const int lo = int(B * w / W), hi = int(B * (w + 1) / W);
    shards[w].assign(batch.begin() + lo, batch.begin() + hi);
    const int n_teacher = int(std::lround(m.config.teacher_fraction * (hi - lo)));
    modes[w].assign(std::size_t(hi - lo), ActMode::kSample);
    std::fill(modes[w].begin(), modes[w].begin() + n_teacher, ActMode::kTeacher);
  }
  const std::vector<std::size_t> local = m.localWorkers();
  for (const std::size_t w : local) envs[w] = m.environments(w, shards[w].size());
  std::vector<std::vector<Trajectory>> trajectories(W);
  std::vector<LearnStats> ls(W);
  double actor_seconds = 0, learner_seconds = 0;  // this process's first worker's
  m.learner->setIteration(m.iteration);
  runOnWorkers(int(local.size()), std::max(1, m.config.threads), [&](int i) {
    const std::size_t w = local[std::size_t(i)];
    auto t0 = std::chrono::steady_clock::now();
    trajectories[w] = m.workers[w].actor->run(envs[w], shards[w], modes[w], m.config.max_steps);
    auto t1 = std::chrono::steady_clock::now();
    ls[w] = m.learnerOf(w).backward(trajectories[w]);
    if (i == 0) {
      actor_seconds = std::chrono::duration<double>(t1 - t0).count();
      learner_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    }
  });
  auto t2 = std::chrono::steady_clock::now();
  if (m.group) {
    m.allreduceGradients();
  } else if (W > 1) {
    std::vector<RcmModel*> replicas;
    for (std::size_t w = 1; w < W; ++w) replicas.push_back(&m.workers[w].replica->model());
    averageGradients(m.learner->model(), replicas);
  }
  m.learner->step();
  m.pullAll();
  learner_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  ++m.iteration;

  // The statistics of every worker's shard; with a group, summed over the processes.
  std::vector<double> sums(11, 0.0);
  for (const std::size_t w : local) {
    const auto& l = ls[w];
    for (const auto [k, v] : std::initializer_list<std::pair<int, double>>{{0, l.loss},
                                                                           {1, l.bc_loss},
                                                                           {2, l.sampled_bc_loss},
                                                                           {3, l.pg_loss},
                                                                           {4, l.value_loss},
                                                                           {5, l.env_loss},
                                                                           {6, l.env_accuracy},
                                                                           {7, l.entropy}})
      sums[std::size_t(k)] += v / double(W);
    sums[8] += l.steps;
    for (const auto& tr : trajectories[w])
      if (tr.mode == ActMode::kSample) sums[9] += tr.total_reward, sums[10] += 1;
  }
  if (m.group) {
    std::vector<torch::Tensor> t{torch::tensor(sums, torch::kFloat64)};
    m.group->allreduceSum(t);
    sums.assign(t[0].data_ptr<double>(), t[0].data_ptr<double>() + sums.size());
  }
  IterationStats s;
  s.iteration = m.iteration;
  s.loss = sums[0], s.bc_loss = sums[1], s.sampled_bc_loss = sums[2], s.pg_loss = sums[3], s.value_loss = sums[4];
  s.env_loss = sums[5], s.env_accuracy = sums[6], s.entropy = sums[7], s.steps = int(sums[8]);
  s.episodes = B;
  if (sums[10] > 0) s.mean_reward = sums[9] / sums[10];
  s.actor_seconds = actor_seconds;
  s.learner_seconds = learner_seconds;
  return s;
}

std::vector<Trajectory> Trainer::rollout(const std::vector<Episode>& episodes, ActMode mode) {
  auto& m = *impl_;
  const std::size_t W = m.workers.size(), chunk = std::size_t(m.config.batch_size);
  const std::size_t n_chunks = (episodes.size() + chunk - 1) / chunk;
  std::vector<std::vector<Environment*>> envs(W);
  for (std::size_t w = 0; w < W; ++w) envs[w] = m.environments(w, std::min(chunk, episodes.size()));
  // Chunk c runs on worker c mod W, so a run's rollouts do not depend on thread timing.
  std::vector<std::vector<Trajectory>> parts(n_chunks);
  runOnWorkers(int(std::min(W, n_chunks)), std::max(1, m.config.threads), [&](int w) {
    for (std::size_t c = std::size_t(w); c < n_chunks; c += W) {
      const std::size_t i = c * chunk, n = std::min(chunk, episodes.size() - i);
      std::vector<Episode> part(episodes.begin() + i, episodes.begin() + i + n);
      envs[w].resize(n);
      parts[c] = m.workers[w].actor->run(envs[w], part, std::vector<ActMode>(n, mode), m.config.max_steps);
    }
  });
  std::vector<Trajectory> out;
  out.reserve(episodes.size());
  for (auto& p : parts)
    for (auto& t : p) out.push_back(std::move(t));
  return out;
}

void Trainer::save(const std::filesystem::path& path) {
  auto& m = *impl_;
  if (!m.group || m.group->rank() == 0) saveCheckpoint(path, m.learner->model(), m.learner->optimizer(), m.meta());
}

void Trainer::shareState() {
  auto& m = *impl_;
  if (m.group) m.shared_rng = m.group->allgatherStrings(m.workers[std::size_t(m.group->rank())].actor->rngState());
}

void Trainer::load(const std::filesystem::path& path) {
  auto& m = *impl_;
  auto meta = loadCheckpoint(path, m.learner->model(), m.learner->optimizer());
  m.pullAll();
  m.iteration = meta.iteration;
  try {
    m.shared_rng.clear();
    for (std::size_t w = 0; w < m.workers.size(); ++w) {
      m.workers[w].actor->setRngState(meta.strings.at(Impl::rngKey(w)));
      if (m.group) m.shared_rng.push_back(meta.strings.at(Impl::rngKey(w)));
    }
    std::istringstream is(meta.strings.at("sampler"));
    if (!(is >> m.epoch >> m.cursor)) throw std::invalid_argument("sampler");
  } catch (const std::exception& e) {
    throw Error(path.string(), std::string("checkpoint has no valid trainer state (") + e.what() + ")");
  }
  m.shuffle();
}

void Trainer::loadParameters(const std::filesystem::path& path) {
  auto& m = *impl_;
  m.iteration = loadCheckpointParameters(path, m.learner->model()).iteration;
  m.pullAll();
}

std::int64_t Trainer::iteration() const { return impl_->iteration; }
const TrainConfig& Trainer::config() const { return impl_->config; }

std::int64_t Trainer::numParameters() const {
  std::int64_t n = 0;
  for (const auto& p : impl_->learner->model()->parameters()) n += p.numel();
  return n;
}

std::vector<std::pair<std::string, std::vector<float>>> Trainer::parameters() const {
  std::vector<std::pair<std::string, std::vector<float>>> out;
  for (const auto& p : impl_->learner->model()->named_parameters()) {
    auto t = p.value().detach().contiguous();
    out.emplace_back(p.key(), std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel()));
  }
  return out;
}

}  // namespace emnav::agent
