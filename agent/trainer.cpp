#include "agent/trainer.h"

#include "agent/actor.h"
#include "agent/checkpoint.h"
#include "agent/learner.h"
#include "agent/runtime.h"
#include "assets/error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace emnav::agent {

struct Trainer::Impl {
  TrainConfig config;
  std::vector<Episode> pool;
  EnvFactory make_env;
  std::vector<std::unique_ptr<Environment>> envs;
  std::unique_ptr<Learner> learner;
  std::unique_ptr<Actor> actor;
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

  std::vector<Environment*> environments(std::size_t n) {
    while (envs.size() < n) envs.push_back(make_env());
    std::vector<Environment*> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(envs[i].get());
    return out;
  }

  CheckpointMeta meta() const {
    CheckpointMeta m;
    m.iteration = iteration;
    m.strings["actor_rng"] = actor->rngState();
    m.strings["sampler"] = std::to_string(epoch) + " " + std::to_string(cursor);
    m.strings["config"] = toJson(config).dump();
    return m;
  }
};

Trainer::Trainer(const TrainConfig& config, std::vector<Episode> train, EnvFactory make_env)
    : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.config = config;
  m.pool = std::move(train);
  m.make_env = std::move(make_env);
  if (m.pool.empty()) throw Error("train", "no training episodes");
  torch::set_num_threads(std::max(1, config.threads));
  torch::manual_seed(config.seed);
  m.learner = std::make_unique<Learner>(RcmModel(config.model), config.learner);
  m.actor = std::make_unique<Actor>(config.model, config.seed ^ 0xA5A5A5A5ull);
  m.actor->pull(m.learner->model());
  m.shuffle();
}

Trainer::~Trainer() = default;

IterationStats Trainer::iterate() {
  auto& m = *impl_;
  auto batch = m.nextBatch();
  const int B = int(batch.size());
  const int n_teacher = int(std::lround(m.config.teacher_fraction * B));
  std::vector<ActMode> modes(B, ActMode::kSample);
  std::fill(modes.begin(), modes.begin() + n_teacher, ActMode::kTeacher);
  auto t0 = std::chrono::steady_clock::now();
  auto trajectories = m.actor->run(m.environments(B), batch, modes, m.config.max_steps);
  auto t1 = std::chrono::steady_clock::now();
  m.learner->setIteration(m.iteration);
  auto ls = m.learner->learn(trajectories);
  m.actor->pull(m.learner->model());
  auto t2 = std::chrono::steady_clock::now();
  ++m.iteration;

  IterationStats s;
  s.iteration = m.iteration;
  s.loss = ls.loss, s.bc_loss = ls.bc_loss, s.sampled_bc_loss = ls.sampled_bc_loss, s.pg_loss = ls.pg_loss, s.value_loss = ls.value_loss;
  s.env_loss = ls.env_loss, s.env_accuracy = ls.env_accuracy, s.entropy = ls.entropy;
  s.episodes = B, s.steps = ls.steps;
  int n_sampled = 0;
  for (const auto& tr : trajectories)
    if (tr.mode == ActMode::kSample) s.mean_reward += tr.total_reward, ++n_sampled;
  if (n_sampled) s.mean_reward /= n_sampled;
  s.actor_seconds = std::chrono::duration<double>(t1 - t0).count();
  s.learner_seconds = std::chrono::duration<double>(t2 - t1).count();
  return s;
}

std::vector<Trajectory> Trainer::rollout(const std::vector<Episode>& episodes, ActMode mode) {
  auto& m = *impl_;
  std::vector<Trajectory> out;
  for (std::size_t i = 0; i < episodes.size(); i += m.config.batch_size) {
    const std::size_t n = std::min<std::size_t>(m.config.batch_size, episodes.size() - i);
    std::vector<Episode> part(episodes.begin() + i, episodes.begin() + i + n);
    auto tr = m.actor->run(m.environments(n), part, std::vector<ActMode>(n, mode), m.config.max_steps);
    for (auto& t : tr) out.push_back(std::move(t));
  }
  return out;
}

void Trainer::save(const std::filesystem::path& path) {
  auto& m = *impl_;
  saveCheckpoint(path, m.learner->model(), m.learner->optimizer(), m.meta());
}

void Trainer::load(const std::filesystem::path& path) {
  auto& m = *impl_;
  auto meta = loadCheckpoint(path, m.learner->model(), m.learner->optimizer());
  m.actor->pull(m.learner->model());
  m.iteration = meta.iteration;
  try {
    m.actor->setRngState(meta.strings.at("actor_rng"));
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
  m.actor->pull(m.learner->model());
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
