#include "agent/train/trainer.h"

#include "agent/train/actor.h"
#include "agent/train/checkpoint.h"
#include "agent/train/learner.h"
#include "agent/train/process_group.h"
#include "agent/train/replicas.h"
#include "agent/train/runtime.h"
#include "agent/train/worker_threads.h"
#include "assets/core/check.h"
#include "assets/core/error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>

namespace emnav::agent {

// rollout()'s largest chunk. 128 rows of the paper preset's views are 38 MB a step.
constexpr std::size_t kRolloutRows = 128;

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
  std::unique_ptr<WorkerThreads> threads;  // one per worker
  std::int64_t iteration = 0;
  int only_worker = -1;  // restrictToWorker(); -1: every worker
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

  // The batches drawn so far (an actor process's batch index): e * P + cursor entries.
  std::int64_t batchesDrawn() const { return (epoch * std::int64_t(pool.size()) + cursor) / config.batch_size; }

  // The state nextBatch() leaves after n batches from the start: draw k (0-based) is epoch
  // k / P's entry k % P, and an epoch's end is left for the next draw to turn.
  void seekBatch(std::int64_t n) {
    const std::int64_t draws = n * config.batch_size, P = std::int64_t(pool.size());
    epoch = draws == 0 ? 0 : (draws - 1) / P;
    cursor = draws == 0 ? 0 : (draws - 1) % P + 1;
    shuffle();
  }

  std::uint64_t actorSeed(std::size_t w) const {
    return (config.seed ^ 0xA5A5A5A5ull) + std::uint64_t(w) * 0x9E3779B97F4A7C15ull;
  }

  Learner& learnerOf(std::size_t w) { return w == 0 ? *learner : *workers[w].replica; }

  // Worker w takes a contiguous shard, each with its own teacher-forced part, so every shard
  // weighs BC and REINFORCE as the whole batch does.
  struct Shards {
    std::vector<std::vector<Episode>> episodes;
    std::vector<std::vector<ActMode>> modes;
    std::size_t batch_size = 0;
  };
  Shards shards(const std::vector<Episode>& batch) const {
    const std::size_t W = workers.size(), B = batch.size();
    Shards sh;
    sh.episodes.resize(W), sh.modes.resize(W), sh.batch_size = B;
    for (std::size_t w = 0; w < W; ++w) {
      const std::size_t lo = B * w / W, hi = B * (w + 1) / W;
      sh.episodes[w].assign(batch.begin() + std::ptrdiff_t(lo), batch.begin() + std::ptrdiff_t(hi));
      const int n_teacher = int(std::lround(config.teacher_fraction * double(hi - lo)));
      sh.modes[w].assign(hi - lo, ActMode::kSample);
      std::fill(sh.modes[w].begin(), sh.modes[w].begin() + n_teacher, ActMode::kTeacher);
    }
    return sh;
  }

  // Iteration statistics as sums (so that processes can add theirs): the losses weighted by
  // 1 / shards, then steps, the sampled trajectories' reward and count, the importance weights'
  // sum and count.
  static constexpr std::size_t kSums = 13;
  static void addStats(std::vector<double>& sums, const LearnStats& l, const std::vector<Trajectory>& trajectories,
                       double shards) {
    const double per[] = {l.loss,       l.bc_loss,  l.sampled_bc_loss, l.pg_loss,
                          l.value_loss, l.env_loss, l.env_accuracy,    l.entropy};
    for (std::size_t k = 0; k < 8; ++k) sums[k] += per[k] / shards;
    sums[8] += l.steps;
    for (const auto& tr : trajectories)
      if (tr.mode == ActMode::kSample) sums[9] += tr.total_reward, sums[10] += 1;
    sums[11] += l.rho_sum, sums[12] += l.sampled_steps;
  }
  IterationStats statsOf(const std::vector<double>& sums, int episodes) const {
    IterationStats s;
    s.iteration = iteration;
    s.loss = sums[0], s.bc_loss = sums[1], s.sampled_bc_loss = sums[2], s.pg_loss = sums[3], s.value_loss = sums[4];
    s.env_loss = sums[5], s.env_accuracy = sums[6], s.entropy = sums[7], s.steps = int(sums[8]);
    s.episodes = episodes;
    if (sums[10] > 0) s.mean_reward = sums[9] / sums[10];
    if (sums[12] > 0) s.mean_rho = sums[11] / sums[12];
    return s;
  }

  // Environments are made here, on the calling thread, before any worker runs.
  std::vector<Environment*> environments(std::size_t w, std::size_t n) {
    auto& envs = workers[w].envs;
    while (envs.size() < n) envs.push_back(make_env());
    std::vector<Environment*> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(envs[i].get());
    return out;
  }

  // The actors and replicas read the learner's parameters in place (shareParameters), so they
  // act and learn with its latest step without a copy. Cheap: O(parameters), no data moves.
  void pullAll() {
    for (auto& wk : workers) {
      wk.actor->pull(learner->model());
      if (wk.replica) shareParameters(learner->model(), wk.replica->model());
    }
  }

  static std::string rngKey(std::size_t w) { return w == 0 ? "actor_rng" : "actor_rng_" + std::to_string(w); }

  // The workers this process runs: all of them, or its rank's alone.
  std::vector<std::size_t> localWorkers() const {
    if (group) return {std::size_t(group->rank())};
    if (only_worker >= 0) return {std::size_t(only_worker)};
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
    EMNAV_CHECK(rng.size() == workers.size(), "Trainer::save with a group needs shareState() first");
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
  for (std::size_t w = 0; w < m.workers.size(); ++w) {
    m.workers[w].actor = std::make_unique<Actor>(config.model, m.actorSeed(w));
    if (w > 0) m.workers[w].replica = std::make_unique<Learner>(RcmModel(config.model), config.learner);
  }
  m.threads = std::make_unique<WorkerThreads>(config.workers, std::max(1, config.threads));
  m.pullAll();
  m.shuffle();
}

Trainer::~Trainer() = default;

IterationStats Trainer::iterate() {
  auto& m = *impl_;
  m.pullAll();
  const Impl::Shards sh = m.shards(m.nextBatch());
  const std::size_t W = m.workers.size();
  const std::vector<std::size_t> local = m.localWorkers();
  std::vector<std::vector<Environment*>> envs(W);
  for (const std::size_t w : local) envs[w] = m.environments(w, sh.episodes[w].size());
  std::vector<std::vector<Trajectory>> trajectories(W);
  std::vector<LearnStats> ls(W);
  double actor_seconds = 0, learner_seconds = 0;  // this process's first worker's
  m.learner->setIteration(m.iteration);
  // The actors act with exactly their learners' parameters (pulled after every step), so the
  // learner's forward of the language encoder would recompute the actor's. Without dropout,
  // the only difference between the two modes there, it runs once, with its graph, and the
  // actor acts on its values.
  const bool share_text = m.config.model.dropout == 0;
  m.threads->run(int(local.size()), [&](int i) {
    const std::size_t w = local[std::size_t(i)];
    auto t0 = std::chrono::steady_clock::now();
    std::optional<EncodedInstructions> text;
    if (share_text) {
      std::vector<const Episode*> eps;
      for (const auto& e : sh.episodes[w]) eps.push_back(&e);
      text = m.learnerOf(w).encode(eps);
    }
    trajectories[w] =
        m.workers[w].actor->run(envs[w], sh.episodes[w], sh.modes[w], m.config.max_steps, text ? &*text : nullptr);
    auto t1 = std::chrono::steady_clock::now();
    ls[w] = m.learnerOf(w).backward(trajectories[w], text ? &*text : nullptr);
    if (i == 0) {
      actor_seconds = std::chrono::duration<double>(t1 - t0).count();
      learner_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    }
  });
  auto t2 = std::chrono::steady_clock::now();
  if (m.group) {
    m.allreduceGradients();
    m.learner->step();
  } else {
    // The replicas' gradients are averaged in by the step, on every worker's thread.
    std::vector<Learner*> replicas;
    for (std::size_t w = 1; w < W; ++w) replicas.push_back(m.workers[w].replica.get());
    m.learner->step(replicas, W > 1 ? m.threads.get() : nullptr);
  }
  learner_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  ++m.iteration;

  // The statistics of every worker's shard; with a group, summed over the processes.
  std::vector<double> sums(Impl::kSums, 0.0);
  for (const std::size_t w : local) Impl::addStats(sums, ls[w], trajectories[w], double(W));
  if (m.group) {
    std::vector<torch::Tensor> t{torch::tensor(sums, torch::kFloat64)};
    m.group->allreduceSum(t);
    sums.assign(t[0].data_ptr<double>(), t[0].data_ptr<double>() + sums.size());
  }
  IterationStats s = m.statsOf(sums, int(sh.batch_size));
  s.actor_seconds = actor_seconds;
  s.learner_seconds = learner_seconds;
  return s;
}

void Trainer::restrictToWorker(int w) {
  auto& m = *impl_;
  EMNAV_CHECK(!m.group && w >= 0 && w < int(m.workers.size()), "Trainer::restrictToWorker: no such worker");
  m.only_worker = w;
}

void Trainer::seekBatch(std::int64_t n) {
  EMNAV_CHECK(n >= 0, "Trainer::seekBatch: a negative batch");
  impl_->seekBatch(n);
}

std::vector<Trajectory> Trainer::act() {
  auto& m = *impl_;
  m.pullAll();
  const std::vector<std::size_t> local = m.localWorkers();
  // An actor process's batch n samples from its own seed: (the worker's seed, n).
  if (m.only_worker >= 0)
    for (const std::size_t w : local)
      m.workers[w].actor->seed(m.actorSeed(w) ^ (std::uint64_t(m.batchesDrawn() + 1) * 0xD1B54A32D192ED03ull));
  const Impl::Shards sh = m.shards(m.nextBatch());
  std::vector<std::vector<Environment*>> envs(m.workers.size());
  for (const std::size_t w : local) envs[w] = m.environments(w, sh.episodes[w].size());
  std::vector<std::vector<Trajectory>> parts(m.workers.size());
  m.threads->run(int(local.size()), [&](int i) {
    const std::size_t w = local[std::size_t(i)];
    parts[w] = m.workers[w].actor->run(envs[w], sh.episodes[w], sh.modes[w], m.config.max_steps);
  });
  std::vector<Trajectory> out;
  for (const std::size_t w : local)
    for (auto& t : parts[w]) out.push_back(std::move(t));
  return out;
}

IterationStats Trainer::learnOn(const std::vector<Trajectory>& batch, double policy_lag) {
  auto& m = *impl_;
  EMNAV_CHECK(!batch.empty(), "Trainer::learnOn: an empty batch");
  const auto t0 = std::chrono::steady_clock::now();
  m.learner->setIteration(m.iteration);
  const LearnStats ls = m.learner->backward(batch);
  m.learner->step();
  ++m.iteration;
  std::vector<double> sums(Impl::kSums, 0.0);
  Impl::addStats(sums, ls, batch, 1.0);
  IterationStats s = m.statsOf(sums, int(batch.size()));
  s.policy_lag = policy_lag;
  s.learner_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

ParameterMessage Trainer::parameterMessage() const {
  ParameterMessage msg;
  msg.policy_version = impl_->iteration;
  for (const auto& p : impl_->learner->model()->named_parameters()) {
    auto t = p.value().detach().contiguous();
    msg.tensors.push_back(
        {p.key(), t.sizes().vec(), std::vector<float>(t.data_ptr<float>(), t.data_ptr<float>() + t.numel())});
  }
  return msg;
}

void Trainer::setParameters(const ParameterMessage& msg, const std::string& source) {
  auto& m = *impl_;
  auto named = m.learner->model()->named_parameters();
  if (msg.tensors.size() != named.size())
    throw Error(source, std::to_string(msg.tensors.size()) + " tensors, but the model has " +
                            std::to_string(named.size()) + " (another model configuration?)");
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < named.size(); ++i) {
    const NamedTensor& t = msg.tensors[i];
    auto& p = named[i].value();
    if (t.name != named[i].key() || t.shape != p.sizes().vec())
      throw Error(source, "tensor " + std::to_string(i) + " is '" + t.name +
                              "' of another shape or name than the model's '" + named[i].key() + "'");
    p.copy_(torch::from_blob(const_cast<float*>(t.values.data()), p.sizes()));
  }
}

const std::vector<Episode>& Trainer::pool() const { return impl_->pool; }

std::vector<Trajectory> Trainer::rollout(const std::vector<Episode>& episodes, ActMode mode) {
  auto& m = *impl_;
  m.pullAll();
  // Chunks of up to kRolloutRows episodes, as many per worker: acting costs mostly per step, not
  // per row, so the fewer the chunks the faster (the training batch is no bound here).
  const std::size_t W = m.workers.size(), n = episodes.size();
  const std::size_t rounds = (n + W * kRolloutRows - 1) / (W * kRolloutRows);
  const std::size_t n_chunks = std::max<std::size_t>(1, rounds * W), chunk = (n + n_chunks - 1) / n_chunks;
  std::vector<std::vector<Environment*>> envs(W);
  for (std::size_t w = 0; w < W; ++w) envs[w] = m.environments(w, std::min(chunk, n));
  // Chunk c runs on worker c mod W, so a run's rollouts do not depend on thread timing.
  std::vector<std::vector<Trajectory>> parts(n_chunks);
  m.threads->run(int(std::min(W, n_chunks)), [&](int w) {
    for (std::size_t c = std::size_t(w); c < n_chunks; c += W) {
      const std::size_t i = c * chunk;
      if (i >= n) break;
      const std::size_t rows = std::min(chunk, n - i);
      std::vector<Episode> part(episodes.begin() + i, episodes.begin() + i + rows);
      envs[w].resize(rows);
      parts[c] = m.workers[w].actor->run(envs[w], part, std::vector<ActMode>(rows, mode), m.config.max_steps);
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
