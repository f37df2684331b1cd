// `emnav bench graph`: nav-graph extraction time per house and per 1000 m^2 of floor
// (generated houses, plus the FZK-Haus IFC model when installed), and Simulator steps per
// second without and with rendering.
#include "assets/core/atomic_file.h"
#include "assets/importer.h"
#include "render/renderer.h"
#include "scenes/house_generator.h"
#include "sim/nav/graph_builder.h"
#include "sim/nav/simulator.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

namespace emnav::tools {
namespace {

struct BenchGraphOptions {
  int houses = 5;
  unsigned seed = 1;
  int steps = 200000;
  int render_steps = 200;
  int batch = 8;
  int width = 320, height = 240;
  std::string ifc = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";
  std::string out = "bench_graph";
};

double seconds(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Random walk: a uniformly chosen navigable location (or a turn when there is none).
double stepsPerSecond(sim::Simulator& s, const sim::NavGraph& g, int steps, unsigned seed) {
  const int b = s.config().batch_size;
  std::mt19937 rng(seed);
  std::vector<std::string> scans(b, g.scan()), vps(b);
  std::vector<float> zeros(b, 0.0f);
  for (int i = 0; i < b; ++i) vps[i] = g.node(int(rng() % unsigned(g.size()))).id;
  s.newEpisode(scans, vps, zeros, zeros);
  std::vector<int> idx(b);
  std::vector<float> head(b);
  const auto t = std::chrono::steady_clock::now();
  int done = 0;
  while (done < steps) {
    const auto& st = s.getState();
    for (int i = 0; i < b; ++i) {
      const int n = int(st[i].navigableLocations.size());
      idx[i] = n > 1 ? 1 + int(rng() % unsigned(n - 1)) : 0;
      head[i] = n > 1 ? 0.0f : 1.0f;
    }
    s.makeAction(idx, head, zeros);
    done += b;
  }
  s.getState();
  return double(done) / seconds(t);
}

}  // namespace

void addBenchGraph(CLI::App& bench) {
  auto o = std::make_shared<BenchGraphOptions>();
  CLI::App* cmd =
      bench.add_subcommand("graph", "Nav-graph extraction time per house and per 1000 m2; Simulator steps/s");
  cmd->add_option("--houses", o->houses, "generated houses to extract graphs from")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the generated houses and of the graphs")->capture_default_str();
  cmd->add_option("--steps", o->steps, "simulator steps without rendering")->capture_default_str();
  cmd->add_option("--render-steps", o->render_steps, "simulator steps with rendering")->capture_default_str();
  cmd->add_option("--batch", o->batch, "simulator batch size")->capture_default_str();
  cmd->add_option("--width", o->width, "rendered view width")->capture_default_str();
  cmd->add_option("--height", o->height, "rendered view height")->capture_default_str();
  cmd->add_option("--ifc", o->ifc, "an extra mesh to time (skipped when absent)")->capture_default_str();
  cmd->add_option("--out", o->out, "output directory (results.json, config.json)")->capture_default_str();
  cmd->callback([o] {
    nlohmann::json res;
    res["houses"] = nlohmann::json::array();
    double total_s = 0, total_area = 0;
    std::shared_ptr<const sim::NavGraph> graph;
    assets::ScenePtr graph_scene;
    auto measure = [&](const std::string& name, const assets::Scene& scene, double area) {
      sim::GraphBuilderConfig cfg;
      cfg.seed = o->seed;
      cfg.scan = name;
      sim::GraphBuildReport rep;
      auto t = std::chrono::steady_clock::now();
      auto g = std::make_shared<const sim::NavGraph>(sim::buildNavGraph(scene, cfg, &rep));
      const double s = seconds(t);
      if (area <= 0) area = rep.walkable_area;
      std::printf(
          "%-16s %6zu tris  %6.1f m2  %4d nodes %4d edges  mean edge %.2f m  degree %.2f  comps %d  %.2f s"
          "  (%.2f s / 1000 m2)\n",
          name.c_str(), scene.triangleCount(), area, g->size(), int(g->edges().size()), g->meanEdgeLength(),
          g->meanDegree(), g->componentCount(), s, s / area * 1000.0);
      std::fflush(stdout);
      res["houses"].push_back({{"name", name},
                               {"triangles", scene.triangleCount()},
                               {"area_m2", area},
                               {"nodes", g->size()},
                               {"edges", g->edges().size()},
                               {"mean_edge", g->meanEdgeLength()},
                               {"mean_degree", g->meanDegree()},
                               {"components", g->componentCount()},
                               {"seconds", s},
                               {"report", rep.toJson()}});
      return std::make_pair(g, s);
    };
    for (int h = 0; h < o->houses; ++h) {
      scenes::HouseParams p;
      p.seed = scenes::houseSeed(o->seed, h);
      scenes::House house = scenes::generateHouse(p);
      double area = 0;
      for (const auto& r : house.scene.regions) area += r.area();
      auto [g, s] = measure("house_" + std::to_string(h), house.scene, area);
      total_s += s, total_area += area;
      if (!graph) graph = g, graph_scene = std::make_shared<const assets::Scene>(std::move(house.scene));
    }
    if (!o->ifc.empty() && std::filesystem::exists(o->ifc)) {
      const assets::Scene s = assets::loadScene(o->ifc);
      measure(std::filesystem::path(o->ifc).stem().string(), s, 0);
    }
    if (total_area > 0) {
      std::printf("generated houses: %.2f s per house, %.2f s per 1000 m2\n", total_s / o->houses,
                  total_s / total_area * 1000.0);
      res["seconds_per_house"] = total_s / o->houses;
      res["seconds_per_1000m2"] = total_s / total_area * 1000.0;
    }
    if (graph) {
      sim::SimulatorConfig sc;
      sc.batch_size = o->batch;
      sim::Simulator plain(sc);
      plain.addScan(graph);
      const double sps = stepsPerSecond(plain, *graph, o->steps, o->seed);
      std::printf("simulator: %.0f steps/s without rendering (batch %d)\n", sps, o->batch);
      res["steps_per_second"] = sps;
      sc.render = true;
      sc.camera.width = o->width, sc.camera.height = o->height;
      sim::Simulator rendered(sc);
      rendered.addScan(graph, render::makeRenderer(graph_scene));
      const double rps = stepsPerSecond(rendered, *graph, o->render_steps, o->seed);
      std::printf("simulator: %.0f steps/s rendering %dx%d RGB+depth+semantics (embree, batch %d)\n", rps, o->width,
                  o->height, o->batch);
      res["steps_per_second_rendering"] = rps;
    }
    writeJsonAtomic(std::filesystem::path(o->out) / "results.json", res);
    writeConfig(o->out, "bench graph",
                {{"houses", o->houses},
                 {"seed", o->seed},
                 {"steps", o->steps},
                 {"render_steps", o->render_steps},
                 {"batch", o->batch},
                 {"width", o->width},
                 {"height", o->height},
                 {"ifc", o->ifc}});
  });
}

}  // namespace emnav::tools
