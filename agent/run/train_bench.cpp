#include "agent/run/train_bench.h"

#include "agent/model/model.h"
#include "agent/train/runtime.h"
#include "agent/train/synthetic_world.h"
#include "agent/train/trainer.h"

#include "agent/distributed/async_training.h"

#include <torch/csrc/autograd/profiler_legacy.h>

#include <algorithm>
#include <chrono>
#include <optional>

namespace emnav::agent {

nlohmann::json TrainBenchResult::toJson() const {
  return {{"preset", preset},
          {"batch", batch},
          {"iterations", iterations},
          {"threads", threads},
          {"workers", workers},
          {"ms_per_iteration", ms_per_iteration},
          {"episodes_per_second", episodes_per_second},
          {"actor_ms", actor_ms},
          {"learner_ms", learner_ms},
          {"steps_per_episode", steps_per_episode},
          {"parameters", parameters},
          {"largest_layer", largest_layer},
          {"gemm", {{"m", gemm_m}, {"k", gemm_k}, {"n", gemm_n}, {"ms", gemm_ms}, {"gflops", gemm_gflops}}},
          {"ideal_ms", ideal_ms},
          {"decoder_ideal_ms", decoder_ideal_ms},
          {"mean_tokens", mean_tokens},
          {"blas", blas}};
}

namespace {

double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// Median time of C = A * B for [m x k] * [k x n] (what a Linear layer does), in seconds.
double timeGemm(std::int64_t m, std::int64_t k, std::int64_t n) {
  torch::NoGradGuard ng;
  auto a = torch::randn({m, k}), b = torch::randn({k, n});
  auto c = torch::mm(a, b);
  std::vector<double> t;
  for (int i = 0; i < 9; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    torch::mm_out(c, a, b);
    t.push_back(seconds(t0));
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

// The bench's inputs and trainer configuration, the same in every process of a job.
struct BenchSetup {
  std::shared_ptr<const SyntheticWorld> world;
  TrainConfig cfg;
  Trainer::EnvFactory factory() const {
    return [w = world] { return w->makeEnvironment(); };
  }
};

BenchSetup benchSetup(const TrainBenchOptions& o) {
  SyntheticWorldConfig wc;
  wc.houses = 2;
  wc.grid = 8;
  wc.feature_dim = ModelConfig::fromPreset(o.preset).feature_dim;
  wc.min_route = o.min_steps - 1;  // moves; the stop is the last step
  wc.max_route = o.max_steps - 1;
  wc.episodes_per_house = std::max(o.batch, 32);
  wc.vln_length = o.vln_tokens;
  wc.ndh_length = o.ndh_tokens;
  wc.seed = o.seed;
  BenchSetup b;
  b.world = SyntheticWorld::create(wc);
  TrainConfig& cfg = b.cfg;
  cfg.model = ModelConfig::fromPreset(o.preset);
  cfg.model.vocab_size = b.world->vocabulary().size();
  cfg.model.num_houses = wc.houses;
  cfg.batch_size = o.batch;
  cfg.teacher_fraction = o.teacher_fraction;
  cfg.max_steps = o.max_steps;
  cfg.seed = o.seed;
  cfg.threads = o.threads;
  cfg.workers = o.workers;
  return b;
}

}  // namespace

TrainBenchResult benchTrain(const TrainBenchOptions& o) {
  const auto blas = configureTorch(o.threads, true);
  const BenchSetup setup = benchSetup(o);
  const TrainConfig& cfg = setup.cfg;
  Trainer trainer(cfg, setup.world->episodes(), setup.factory());

  TrainBenchResult r;
  r.preset = o.preset, r.batch = o.batch, r.iterations = o.iterations, r.threads = o.threads, r.workers = o.workers;
  r.parameters = trainer.numParameters();
  r.blas = blas.kind + " (" + blas.library + ", " + std::to_string(int(blas.gflops)) + " GFLOP/s at 512^2)";
  trainer.iterate();  // warm-up: first-touch of every buffer
  double total = 0, actor = 0, learner = 0, steps = 0;
  std::optional<torch::autograd::profiler::RecordProfile> profile;
  if (!o.profile.empty()) profile.emplace(o.profile);
  for (int i = 0; i < o.iterations; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    auto s = trainer.iterate();
    total += seconds(t0);
    actor += s.actor_seconds, learner += s.learner_seconds;
    steps += double(s.steps) / s.episodes;
  }
  profile.reset();  // writes the trace
  r.ms_per_iteration = 1e3 * total / o.iterations;
  r.actor_ms = 1e3 * actor / o.iterations;
  r.learner_ms = 1e3 * learner / o.iterations;
  r.episodes_per_second = o.batch * o.iterations / total;
  r.steps_per_episode = steps / o.iterations;

  // The largest layer by multiply-adds per step: the view key projection over 36 views, the
  // trajectory LSTM's input weights, or the candidate projection.
  const auto& m = cfg.model;
  const std::int64_t B = o.batch, F = m.feature_dim, A = m.attention_dim, H = m.decoder_hidden;
  const std::int64_t in = m.prev_action_input ? 2 * F : F;
  struct Shape {
    const char* name;
    std::int64_t m, k, n;
  };
  std::vector<Shape> shapes = {{"view_keys [B*36 x F] * [F x A]", B * kNumViews, F, A},
                               {"trajectory LSTM input [B x in] * [in x 4H]", B, in, 4 * H},
                               {"candidate projection [B*K x F] * [F x A]", B * 5, F, A}};
  auto big = *std::max_element(shapes.begin(), shapes.end(),
                               [](const Shape& a, const Shape& b) { return a.m * a.k * a.n < b.m * b.k * b.n; });
  r.largest_layer = big.name;
  r.gemm_m = big.m, r.gemm_k = big.k, r.gemm_n = big.n;
  const double g = timeGemm(big.m, big.k, big.n);
  r.gemm_ms = 1e3 * g;
  r.gemm_gflops = 2.0 * big.m * big.k * big.n / g / 1e9;
  // Per iteration: actor forward (1x) + learner forward (1x) + backward (~2x) over every step,
  // and as much for the instructions' encoding.
  double tokens = 0;
  for (const auto& e : setup.world->episodes()) tokens += double(std::max<std::size_t>(1, e.tokens.size()));
  r.mean_tokens = tokens / double(std::max<std::size_t>(1, setup.world->episodes().size()));
  const double decoder = 4.0 * stepMultiplyAdds(m, 5, (o.vln_tokens + o.ndh_tokens) / 2) * B * r.steps_per_episode;
  const double encoder = 4.0 * encoderMultiplyAdds(m, r.mean_tokens) * B;
  r.decoder_ideal_ms = 1e3 * 2.0 * decoder / (r.gemm_gflops * 1e9);
  r.ideal_ms = 1e3 * 2.0 * (decoder + encoder) / (r.gemm_gflops * 1e9);
  return r;
}

nlohmann::json AsyncBenchResult::toJson() const {
  return {{"processes", processes},
          {"actors", actors},
          {"iterations", iterations},
          {"episodes_per_second", episodes_per_second},
          {"ms_per_iteration", ms_per_iteration},
          {"learner_ms", learner_ms},
          {"wait_ms", wait_ms},
          {"learner_utilisation", learner_utilisation},
          {"actor_act_ms", actor_act_ms},
          {"actor_wait_ms", actor_wait_ms},
          {"policy_lag", policy_lag},
          {"parameter_bytes", parameter_bytes},
          {"trajectory_bytes_per_episode", trajectory_bytes_per_episode}};
}

AsyncBenchResult benchAsyncLearner(const TrainBenchOptions& o, const AsyncOptions& async, const JobEnvironment& env) {
  configureTorch(o.threads, false);
  BenchSetup setup = benchSetup(o);
  setup.cfg.workers = env.world_size - 1;
  setup.cfg.learner.vtrace = true;
  Trainer trainer(setup.cfg, setup.world->episodes(), setup.factory());
  AsyncLearner learner(env, async, trainer, setup.factory(), std::chrono::seconds(600));
  learner.iterate();  // warm-up: the actors start, connect and fill their queues
  const std::size_t bytes0 = learner.bytesReceived(), episodes0 = learner.episodesReceived();
  AsyncBenchResult r;
  r.processes = env.world_size, r.actors = env.world_size - 1, r.iterations = o.iterations;
  double learn = 0, wait = 0, act = 0, actor_wait = 0, lag = 0, episodes = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.iterations; ++i) {
    const IterationStats s = learner.iterate();
    learn += s.learner_seconds, wait += s.actor_seconds, act += s.actor_act_seconds;
    actor_wait += s.actor_wait_seconds, lag += s.policy_lag, episodes += s.episodes;
  }
  const double total = seconds(t0);
  learner.finish();
  const double n = o.iterations;
  r.ms_per_iteration = 1e3 * total / n;
  r.episodes_per_second = episodes / total;
  r.learner_ms = 1e3 * learn / n, r.wait_ms = 1e3 * wait / n;
  r.learner_utilisation = learn / total;
  r.actor_act_ms = 1e3 * act / n, r.actor_wait_ms = 1e3 * actor_wait / n, r.policy_lag = lag / n;
  r.parameter_bytes = learner.parameterBytes();
  r.trajectory_bytes_per_episode = double(learner.bytesReceived() - bytes0) /
                                   double(std::max<std::size_t>(1, learner.episodesReceived() - episodes0));
  return r;
}

void benchAsyncActor(const TrainBenchOptions& o, const AsyncOptions& async, const JobEnvironment& env) {
  configureTorch(o.threads, false);
  BenchSetup setup = benchSetup(o);
  setup.cfg.workers = env.world_size - 1;
  Trainer trainer(setup.cfg, setup.world->episodes(), setup.factory());
  trainer.restrictToWorker(env.rank - 1);
  runActor(env, async, trainer, std::chrono::seconds(600));
}

}  // namespace emnav::agent
