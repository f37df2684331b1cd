// `emnav bench train`: training episodes/s and ms per iteration (actor rollout + learner
// update) for the small and paper presets on synthetic inputs of realistic shapes (30-token
// VLN / 80-token NDH instructions, 36 views, ~5 candidates, 6-15 steps), next to one dense
// matrix product of the model's largest layer measured in the same run (the ceiling).
#include "agent/runtime.h"
#include "agent/train_bench.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"

#include <cstdio>
#include <sstream>

namespace emnav::tools {
namespace {

struct BenchTrainConfig {
  std::string presets = "small,paper";
  int batch = 32;
  int iterations = 5;
  int threads = 2;
  std::string workers = "1";
  std::string allocator = "keep-heap";
  int seed = 1;
  std::string out;
};

// The options, once: the key in OUT/config.json and the flag (config_flags.h).
template <class V>
void visitFields(V& v, BenchTrainConfig& c) {
  using agent::Flag;
  v("presets", c.presets, Flag("--presets", "model presets, comma separated (small, paper)"));
  v("batch", c.batch, Flag("--batch", "episodes per iteration"));
  v("iterations", c.iterations, Flag("--iterations", "timed iterations (after one warm-up)"));
  v("threads", c.threads, Flag("--threads", "torch threads per worker"));
  v("workers", c.workers,
    Flag("--workers",
         "data-parallel worker counts, comma separated, each timed in turn (e.g. 1,2: the ratio is "
         "printed)"));
  v("allocator", c.allocator, Flag("--allocator", "keep-heap (mallopt: freed memory stays mapped) or default"));
  v("seed", c.seed, Flag("--seed", "seed of the synthetic inputs and the model"));
  v("out", c.out, Flag("--out", "folder for bench_train.json and config.json (none: print only)").noDefault());
}

void runBenchTrain(const BenchTrainConfig& cfg) {
  if (cfg.allocator != "keep-heap" && cfg.allocator != "default")
    throw Error("--allocator", "expected keep-heap or default, got '" + cfg.allocator + "'");
  if (cfg.batch < 1 || cfg.iterations < 1 || cfg.threads < 1)
    throw Error("--batch/--iterations/--threads", "must be positive");
  agent::tuneAllocator(cfg.allocator == "keep-heap" ? agent::AllocatorTuning::kKeepHeap
                                                    : agent::AllocatorTuning::kNone);
  const std::vector<std::string> presets = splitCommas(cfg.presets);
  nlohmann::json results = nlohmann::json::array();
  const std::vector<int> workers = parseIntList("--workers", cfg.workers);
  for (int w : workers)
    if (w > cfg.batch) throw Error("--workers", "a worker count exceeds the batch size " + std::to_string(cfg.batch));
  std::printf("allocator %s, GLIBC_TUNABLES='%s', %d threads per worker, batch %d, %d timed iterations\n",
              cfg.allocator.c_str(), agent::glibcTunables().c_str(), cfg.threads, cfg.batch, cfg.iterations);
  std::printf("%-6s %7s %10s %8s %8s %9s %9s %7s  %-44s %9s %8s %9s\n", "preset", "workers", "params", "ms/iter",
              "ep/s", "actor ms", "learn ms", "steps", "largest layer (one GEMM)", "gemm ms", "GFLOP/s", "ideal ms");
  for (const auto& p : presets) {
    double first_ms = 0;
    for (int nw : workers) {
      agent::TrainBenchOptions o;
      o.preset = p;
      o.batch = cfg.batch;
      o.iterations = cfg.iterations;
      o.threads = cfg.threads;
      o.workers = nw;
      o.seed = std::uint64_t(cfg.seed);
      auto r = agent::benchTrain(o);
      std::ostringstream shape;
      shape << r.gemm_m << "x" << r.gemm_k << " * " << r.gemm_k << "x" << r.gemm_n;
      std::printf("%-6s %7d %10lld %8.1f %8.1f %9.1f %9.1f %7.1f  %-44s %9.3f %8.1f %9.1f", p.c_str(), nw,
                  (long long)r.parameters, r.ms_per_iteration, r.episodes_per_second, r.actor_ms, r.learner_ms,
                  r.steps_per_episode, shape.str().c_str(), r.gemm_ms, r.gemm_gflops, r.ideal_ms);
      if (first_ms > 0) std::printf("  speed-up %.2fx over %d worker(s)", first_ms / r.ms_per_iteration, workers[0]);
      std::printf("\n");
      if (first_ms == 0) first_ms = r.ms_per_iteration;
      results.push_back(r.toJson());
    }
  }
  if (!results.empty()) std::printf("BLAS: %s\n", results[0]["blas"].get<std::string>().c_str());
  if (!cfg.out.empty()) {
    const std::filesystem::path dir(cfg.out);
    std::filesystem::create_directories(dir);
    writeJsonAtomic(dir / "bench_train.json",
                    {{"results", results}, {"allocator", cfg.allocator}, {"glibc_tunables", agent::glibcTunables()}});
    writeConfig(dir, "bench train", agent::fieldsToJson(cfg));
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
  c->callback([cfg] { runBenchTrain(*cfg); });
}

}  // namespace emnav::tools
