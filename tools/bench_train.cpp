// `emnav bench train`: training episodes/s and ms per iteration (actor rollout + learner
// update) for the small and paper presets on synthetic inputs of realistic shapes (30-token
// VLN / 80-token NDH instructions, 36 views, ~5 candidates, 6-15 steps), next to one dense
// matrix product of the model's largest layer measured in the same run (the ceiling).
#include "agent/formats/job_environment.h"
#include "agent/run/train_bench.h"
#include "agent/train/runtime.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tools/child_processes.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"

#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <sstream>

namespace emnav::tools {
namespace {

struct BenchTrainConfig {
  std::string presets = "small,paper";
  int batch = 32;
  int iterations = 5;
  int threads = 2;
  int total_threads = 0;  // > 0: each worker count N runs total_threads / N threads a worker
  std::string workers = "1";
  std::string processes;  // "": no asynchronous job
  int publish_every = 1;
  std::string profile;
  std::string allocator = "keep-heap";
  int seed = 1;
  std::string out;
};

// The options, once: the key in OUT/config.json and the flag (config_flags.h).
template <class V>
void visitFields(V& v, BenchTrainConfig& c) {
  v("presets", c.presets, Flag("--presets", "model presets, comma separated (small, paper)"));
  v("batch", c.batch, Flag("--batch", "episodes per iteration"));
  v("iterations", c.iterations, Flag("--iterations", "timed iterations (after one warm-up)"));
  v("threads", c.threads, Flag("--threads", "torch threads per worker"));
  v("total_threads", c.total_threads,
    Flag("--total-threads",
         "T: each worker count N runs T / N threads a worker instead of --threads, so that the ratio compares "
         "the same total threads (e.g. --workers 1,2 --total-threads 2)")
        .noDefault());
  v("workers", c.workers,
    Flag("--workers",
         "data-parallel worker counts, comma separated, each timed in turn (e.g. 1,2: the ratio is "
         "printed)"));
  v("processes", c.processes,
    Flag("--processes",
         "process counts of the asynchronous actor-learner on loopback, comma separated (e.g. 1,2,3: 1 is one "
         "process acting and learning in turn; N > 1 is 1 learner + N-1 actor processes)")
        .noDefault());
  v("publish_every", c.publish_every,
    Flag("--publish-every", "asynchronous jobs: parameters published every K updates"));
  v("profile", c.profile,
    Flag("--profile",
         "LibTorch's profiler over the first run's timed iterations: a Chrome trace (chrome://tracing) here")
        .noDefault());
  v("allocator", c.allocator, Flag("--allocator", "keep-heap (mallopt: freed memory stays mapped) or default"));
  v("seed", c.seed, Flag("--seed", "seed of the synthetic inputs and the model"));
  v("out", c.out, Flag("--out", "folder for bench_train.json and config.json (none: print only)").noDefault());
}

agent::TrainBenchOptions optionsOf(const BenchTrainConfig& cfg, const std::string& preset, int workers) {
  agent::TrainBenchOptions o;
  o.preset = preset;
  o.batch = cfg.batch;
  o.iterations = cfg.iterations;
  o.threads = cfg.total_threads > 0 ? cfg.total_threads / workers : cfg.threads;
  o.workers = workers;
  o.seed = std::uint64_t(cfg.seed);
  return o;
}

// The asynchronous job per process count: this process learns, children act. Returns the rows.
nlohmann::json benchProcesses(const BenchTrainConfig& cfg, const std::string& preset) {
  const std::vector<int> counts = parseIntList("--processes", cfg.processes);
  agent::AsyncOptions async;
  async.publish_every = cfg.publish_every;
  nlohmann::json rows = nlohmann::json::array();
  std::printf(
      "\nasynchronous actor-learner, preset %s, batch %d, %d thread(s) a process, parameters every %d "
      "update(s)\n",
      preset.c_str(), cfg.batch, cfg.threads, cfg.publish_every);
  std::printf("%9s %6s %8s %8s %9s %9s %8s %10s %10s %6s %9s %9s\n", "processes", "ep/s", "speed-up", "ms/upd",
              "learn ms", "wait ms", "learner%", "act ms", "actor wait", "lag", "params KB", "B/episode");
  double base = 0;
  for (const int n : counts) {
    if (n < 1 || n - 1 > cfg.batch) throw Error("--processes", "counts must be 1 .. batch + 1");
    agent::AsyncBenchResult r;
    if (n == 1) {
      const agent::TrainBenchResult one = agent::benchTrain(optionsOf(cfg, preset, 1));
      r.processes = 1, r.iterations = cfg.iterations, r.episodes_per_second = one.episodes_per_second;
      r.ms_per_iteration = one.ms_per_iteration, r.learner_ms = one.learner_ms, r.actor_act_ms = one.actor_ms;
      r.learner_utilisation = one.learner_ms / one.ms_per_iteration;
    } else {
      const int port = freePort();
      std::vector<std::string> argv{"emnav",
                                    "bench",
                                    "train",
                                    "--presets",
                                    preset,
                                    "--batch",
                                    std::to_string(cfg.batch),
                                    "--iterations",
                                    std::to_string(cfg.iterations),
                                    "--threads",
                                    std::to_string(cfg.threads),
                                    "--seed",
                                    std::to_string(cfg.seed),
                                    "--publish-every",
                                    std::to_string(cfg.publish_every),
                                    "--bench-actor"};
      std::vector<pid_t> actors;
      for (int rank = 1; rank < n; ++rank) actors.push_back(startEmnav(argv, jobVariables(rank, rank, n, port)));
      agent::JobEnvironment env;
      env.master_port = port, env.rank = 0, env.world_size = n;
      try {
        r = agent::benchAsyncLearner(optionsOf(cfg, preset, n - 1), async, env);
      } catch (...) {
        for (const pid_t p : actors) ::kill(p, SIGKILL);
        for (const pid_t p : actors) ::waitpid(p, nullptr, 0);
        throw;
      }
      for (const pid_t p : actors) {
        int st = 0;
        ::waitpid(p, &st, 0);
        if (exitStatusOf(st) != 0)
          throw Error("bench train", "an actor process exited with status " + std::to_string(exitStatusOf(st)));
      }
    }
    if (base == 0) base = r.episodes_per_second;
    std::printf("%9d %6.1f %7.2fx %8.1f %9.1f %9.1f %7.0f%% %10.1f %10.1f %6.2f %9.1f %9.0f\n", n,
                r.episodes_per_second, r.episodes_per_second / base, r.ms_per_iteration, r.learner_ms, r.wait_ms,
                100 * r.learner_utilisation, r.actor_act_ms, r.actor_wait_ms, r.policy_lag, r.parameter_bytes / 1024.0,
                r.trajectory_bytes_per_episode);
    nlohmann::json j = r.toJson();
    j["preset"] = preset;
    rows.push_back(j);
  }
  return rows;
}

void runBenchTrain(const BenchTrainConfig& cfg, bool bench_actor) {
  if (bench_actor) {  // a child of benchProcesses: one actor of its job
    agent::AsyncOptions async;
    async.publish_every = cfg.publish_every;
    agent::benchAsyncActor(optionsOf(cfg, splitCommas(cfg.presets).at(0), 1), async,
                           agent::JobEnvironment::fromEnvironment());
    return;
  }
  if (cfg.allocator != "keep-heap" && cfg.allocator != "default")
    throw Error("--allocator", "expected keep-heap or default, got '" + cfg.allocator + "'");
  if (cfg.batch < 1 || cfg.iterations < 1 || cfg.threads < 1)
    throw Error("--batch/--iterations/--threads", "must be positive");
  agent::tuneAllocator(cfg.allocator == "keep-heap" ? agent::AllocatorTuning::kKeepHeap
                                                    : agent::AllocatorTuning::kNone);
  const std::vector<std::string> presets = splitCommas(cfg.presets);
  nlohmann::json results = nlohmann::json::array();
  const std::vector<int> workers = parseIntList("--workers", cfg.workers);
  for (int w : workers) {
    if (w > cfg.batch) throw Error("--workers", "a worker count exceeds the batch size " + std::to_string(cfg.batch));
    if (cfg.total_threads < 0 || (cfg.total_threads > 0 && cfg.total_threads % w != 0))
      throw Error("--total-threads", std::to_string(cfg.total_threads) +
                                         " is not a positive multiple of the worker count " + std::to_string(w));
  }
  const std::string threads = cfg.total_threads > 0
                                  ? std::to_string(cfg.total_threads) + " threads in all (T / workers each)"
                                  : std::to_string(cfg.threads) + " threads per worker";
  std::printf("allocator %s, GLIBC_TUNABLES='%s', %s, batch %d, %d timed iterations\n", cfg.allocator.c_str(),
              agent::glibcTunables().c_str(), threads.c_str(), cfg.batch, cfg.iterations);
  std::printf("%-6s %7s %10s %8s %8s %9s %9s %7s  %-44s %9s %8s %9s %9s %13s\n", "preset", "workers", "params",
              "ms/iter", "ep/s", "actor ms", "learn ms", "steps", "largest layer (one GEMM)", "gemm ms", "GFLOP/s",
              "ideal ms", "of ideal", "decoder ideal");
  for (const auto& p : presets) {
    double first_ms = 0;
    for (int nw : workers) {
      agent::TrainBenchOptions o = optionsOf(cfg, p, nw);
      if (results.empty()) o.profile = cfg.profile;
      auto r = agent::benchTrain(o);
      std::ostringstream shape;
      shape << r.gemm_m << "x" << r.gemm_k << " * " << r.gemm_k << "x" << r.gemm_n;
      std::printf("%-6s %7d %10lld %8.1f %8.1f %9.1f %9.1f %7.1f  %-44s %9.3f %8.1f %9.1f %8.1f%% %8.1f (%.1f%%)",
                  p.c_str(), nw, (long long)r.parameters, r.ms_per_iteration, r.episodes_per_second, r.actor_ms,
                  r.learner_ms, r.steps_per_episode, shape.str().c_str(), r.gemm_ms, r.gemm_gflops, r.ideal_ms,
                  100 * r.ideal_ms / r.ms_per_iteration, r.decoder_ideal_ms,
                  100 * r.decoder_ideal_ms / r.ms_per_iteration);
      if (first_ms > 0)
        std::printf("  speed-up %.2fx over %d worker(s) x %d thread(s)", first_ms / r.ms_per_iteration, workers[0],
                    optionsOf(cfg, p, workers[0]).threads);
      std::printf("\n");
      if (first_ms == 0) first_ms = r.ms_per_iteration;
      results.push_back(r.toJson());
    }
  }
  if (!results.empty()) std::printf("BLAS: %s\n", results[0]["blas"].get<std::string>().c_str());
  nlohmann::json processes = nlohmann::json::array();
  if (!cfg.processes.empty())
    for (const auto& p : presets)
      for (auto& row : benchProcesses(cfg, p)) processes.push_back(std::move(row));
  if (!cfg.out.empty()) {
    const std::filesystem::path dir(cfg.out);
    std::filesystem::create_directories(dir);
    writeJsonAtomic(dir / "bench_train.json", {{"results", results},
                                               {"processes", processes},
                                               {"allocator", cfg.allocator},
                                               {"glibc_tunables", agent::glibcTunables()}});
    writeConfig(dir, "bench train", fieldsToJson(cfg));
    std::printf("wrote %s\n", (dir / "bench_train.json").c_str());
  }
}

}  // namespace

void addBenchTrain(CLI::App& bench) {
  auto cfg = std::make_shared<BenchTrainConfig>();
  CLI::App* c = bench.add_subcommand(
      "train",
      "Training episodes/s and ms per iteration (actor + learner) per preset on synthetic inputs of "
      "realistic shapes, next to one dense product of the model's largest layer");
  addFlags(*c, *cfg);
  auto actor = std::make_shared<bool>(false);
  c->add_flag("--bench-actor", *actor, "(internal) run as an actor of --processes' job")->group("");
  c->callback([cfg, actor] { runBenchTrain(*cfg, *actor); });
}

}  // namespace emnav::tools
