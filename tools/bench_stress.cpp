// `emnav bench stress`: the simulator and renderer under many threads, as rollouts and Python
// use them (issue #22's load test). Each thread has its own Simulator over the same shared
// houses, graphs and renderers and loops: a new episode at a random viewpoint, steps along
// random edges rendering the current view, and now and then a 36-view panorama. Resident memory
// is sampled throughout; the run is flat when the last sample is within --tolerance of the one
// after the first minute (MatterSim leaked in newEpisode; habitat users report memory climbing).
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "render/renderer.h"
#include "scenes/house_generator.h"
#include "sim/nav/graph_builder.h"
#include "sim/nav/simulator.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

namespace emnav::tools {
namespace {

struct BenchStressOptions {
  int threads = 16;
  double minutes = 30;
  int houses = 3;
  unsigned seed = 1;
  int width = 160, height = 120;
  int panorama_every = 50;  // steps between a thread's panoramas
  double sample_seconds = 10;
  double baseline_minutes = 1;  // the sample the end is compared with
  double tolerance = 0.05;
  std::string out = "bench_stress";
};

// Resident set size of this process (/proc/self/statm), bytes.
double residentBytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE));
}

struct Shared {
  std::vector<sim::NavGraphPtr> graphs;
  std::vector<std::shared_ptr<const render::Renderer>> renderers;
  std::atomic<bool> stop{false};
  std::atomic<long> steps{0}, episodes{0}, panoramas{0};
};

void worker(const BenchStressOptions& o, Shared& sh, unsigned seed) {
  sim::SimulatorConfig cfg;
  cfg.render = true;
  cfg.camera.width = o.width, cfg.camera.height = o.height;
  sim::Simulator s(cfg);
  for (std::size_t h = 0; h < sh.graphs.size(); ++h) s.addScan(sh.graphs[h], sh.renderers[h]);
  std::mt19937 rng(seed);
  const render::Intrinsics pano_k{o.width / 2, o.height / 2, float(M_PI) / 3.0f};
  long step = 0;
  while (!sh.stop.load(std::memory_order_relaxed)) {
    const auto& g = *sh.graphs[rng() % sh.graphs.size()];
    const std::string vp = g.node(int(rng() % unsigned(g.size()))).id;
    s.newEpisode({g.scan()}, {vp}, {float(rng() % 360) * float(M_PI) / 180.0f}, {0.0f});
    ++sh.episodes;
    for (int k = 0; k < 10 && !sh.stop.load(std::memory_order_relaxed); ++k, ++step) {
      const auto& st = s.getState();  // renders the current view
      const int n = int(st[0].navigableLocations.size());
      s.makeAction({n > 1 ? 1 + int(rng() % unsigned(n - 1)) : 0}, {n > 1 ? 0.0f : 1.0f}, {0.0f});
      ++sh.steps;
      if (o.panorama_every > 0 && step % o.panorama_every == 0) {
        s.panorama(0, pano_k);
        ++sh.panoramas;
      }
    }
  }
}

}  // namespace

void addBenchStress(CLI::App& bench) {
  auto o = std::make_shared<BenchStressOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "stress", "Simulator + renderer under many threads for a long time: steps/s and resident memory over time");
  cmd->add_option("--threads", o->threads, "threads, each with its own Simulator")->capture_default_str();
  cmd->add_option("--minutes", o->minutes, "how long")->capture_default_str();
  cmd->add_option("--houses", o->houses, "generated houses (shared by all threads)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the houses and the walks")->capture_default_str();
  cmd->add_option("--width", o->width, "rendered view width")->capture_default_str();
  cmd->add_option("--height", o->height, "rendered view height")->capture_default_str();
  cmd->add_option("--panorama-every", o->panorama_every, "steps between a thread's 36-view panoramas (0 = none)")
      ->capture_default_str();
  cmd->add_option("--sample-seconds", o->sample_seconds, "resident memory sampled every N seconds")
      ->capture_default_str();
  cmd->add_option("--baseline-minutes", o->baseline_minutes, "the sample the last one is compared with")
      ->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance, "flat: last sample within this share of the baseline")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (results.json, config.json)")->capture_default_str();
  cmd->callback([o] {
    if (o->threads < 1 || o->houses < 1 || !(o->minutes > 0) || !(o->sample_seconds > 0))
      throw Error("bench stress", "--threads, --houses, --minutes and --sample-seconds must be positive");
    using Clock = std::chrono::steady_clock;
    Shared sh;
    for (int h = 0; h < o->houses; ++h) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(o->seed, h);
      auto scene = std::make_shared<const assets::Scene>(scenes::generateHouse(p).scene);
      sim::GraphBuilderConfig gc;
      gc.seed = o->seed;
      gc.scan = "house_" + std::to_string(h);
      sh.graphs.push_back(std::make_shared<const sim::NavGraph>(sim::buildNavGraph(*scene, gc)));
      sh.renderers.push_back(render::makeRenderer(scene));
    }
    std::printf("%d houses, %d threads, %dx%d views, a panorama every %d steps, %.1f min\n", o->houses, o->threads,
                o->width, o->height, o->panorama_every, o->minutes);
    const auto t0 = Clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < o->threads; ++t) pool.emplace_back(worker, std::cref(*o), std::ref(sh), o->seed * 1000u + t);

    nlohmann::json samples = nlohmann::json::array();
    double baseline = -1, peak = 0, last = 0;
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    const double end = o->minutes * 60;
    for (double next = 0; elapsed() < end;) {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(next, end) - elapsed()));
      const double t = elapsed(), rss = residentBytes();
      last = rss, peak = std::max(peak, rss);
      if (baseline < 0 && t >= o->baseline_minutes * 60) baseline = rss;
      samples.push_back({{"seconds", t}, {"rss_mb", rss / 1e6}, {"steps", sh.steps.load()}});
      std::printf("\r%6.0f s  rss %7.1f MB  peak %7.1f MB  %9ld steps  %7ld episodes  %6ld panoramas", t, rss / 1e6,
                  peak / 1e6, sh.steps.load(), sh.episodes.load(), sh.panoramas.load());
      std::fflush(stdout);
      next = t + o->sample_seconds;
    }
    sh.stop = true;
    for (auto& t : pool) t.join();
    const double seconds = elapsed();
    if (baseline < 0) baseline = samples.front()["rss_mb"].get<double>() * 1e6;
    const double growth = last / baseline - 1;
    const bool flat = growth <= o->tolerance;
    std::printf("\n%.0f steps/s, %.1f panoramas/s over %d threads\n", double(sh.steps) / seconds,
                double(sh.panoramas) / seconds, o->threads);
    std::printf("resident memory: %.1f MB after %.1f min, peak %.1f MB, end %.1f MB (%+.1f %%): %s\n", baseline / 1e6,
                o->baseline_minutes, peak / 1e6, last / 1e6, 100 * growth, flat ? "flat" : "GROWING");
    const nlohmann::json res = {{"threads", o->threads},
                                {"minutes", o->minutes},
                                {"steps", sh.steps.load()},
                                {"episodes", sh.episodes.load()},
                                {"panoramas", sh.panoramas.load()},
                                {"steps_per_second", double(sh.steps) / seconds},
                                {"rss_baseline_mb", baseline / 1e6},
                                {"rss_peak_mb", peak / 1e6},
                                {"rss_end_mb", last / 1e6},
                                {"growth", growth},
                                {"flat", flat},
                                {"samples", samples}};
    writeJsonAtomic(std::filesystem::path(o->out) / "results.json", res);
    writeConfig(o->out, "bench stress",
                {{"threads", o->threads},
                 {"minutes", o->minutes},
                 {"houses", o->houses},
                 {"seed", o->seed},
                 {"width", o->width},
                 {"height", o->height},
                 {"panorama_every", o->panorama_every},
                 {"sample_seconds", o->sample_seconds},
                 {"baseline_minutes", o->baseline_minutes},
                 {"tolerance", o->tolerance}});
    if (!flat) throw Error((std::filesystem::path(o->out) / "results.json").string(), "resident memory grew");
  });
}

}  // namespace emnav::tools
