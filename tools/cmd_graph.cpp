// `emnav graph --scene FILE`: extract a Matterport-like nav graph from a mesh and write
// <scan>_connectivity.json, <scan>_graph.json (emnav's extras), <scan>_graph.png (top-down
// image over the floor plan), <scan>_report.json and config.json under --out.
// `emnav graph --stats FILE|DIR`: nodes, edges, mean edge length, mean degree, components
// and rooms covered of a connectivity file (or of every one in a directory).
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "assets/importer.h"
#include "render/image_io.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/dwellings.h"
#include "sim/nav/graph_builder.h"
#include "sim/nav/graph_image.h"
#include "sim/nav/house_graph_settings.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct GraphOptions {
  std::string scene, stats, out = "graphs", scan, up = "auto";
  float scale = 1.0f;
  bool image = true;
};

using GraphFlags = FlagOverrides<sim::GraphBuilderConfig>;

// The builder's settings: the defaults, then a house folder's house.json graph_settings, then
// the flags given (they win). Prints the house's settings that took effect.
sim::GraphBuilderConfig graphSettings(const GraphOptions& o, const GraphFlags& flags) {
  sim::GraphBuilderConfig defaults;
  defaults.scan = o.scan.empty() ? sim::scanNameOfMesh(o.scene) : o.scan;
  sim::GraphBuilderConfig house = defaults;
  sim::applyHouseGraphSettings(o.scene, house);
  sim::GraphBuilderConfig cfg = house;
  flags.applyTo(cfg);
  const std::vector<std::string> from_house = sim::changedSettings(defaults, house),
                                 in_effect = sim::changedSettings(defaults, cfg);
  std::string list;
  for (const auto& s : from_house)
    if (std::find(in_effect.begin(), in_effect.end(), s) != in_effect.end()) list += (list.empty() ? "" : ", ") + s;
  if (!list.empty())
    std::printf("graph settings from %s: %s (flags override them)\n",
                (fs::path(o.scene).parent_path() / "house.json").string().c_str(), list.c_str());
  return cfg;
}

void printStats(const sim::NavGraph& g, const sim::GraphSidecar& side) {
  std::set<int> rooms;
  for (const auto& n : g.nodes())
    if (n.room >= 0) rooms.insert(n.room);
  std::printf("%-24s nodes %5d  edges %5zu  mean edge %.2f m  mean degree %.2f  components %d", g.scan().c_str(),
              g.size(), g.edges().size(), g.meanEdgeLength(), g.meanDegree(), g.componentCount());
  if (!side.rooms.empty())
    std::printf("  rooms covered %zu/%zu", rooms.size(), side.rooms.size());
  else if (!rooms.empty())
    std::printf("  rooms with nodes %zu", rooms.size());
  std::printf("\n");
}

void runStats(const GraphOptions& o) {
  const fs::path p = o.stats;
  if (fs::is_directory(p)) {
    std::size_t nodes = 0, edges = 0, graphs = 0;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(p))
      if (e.path().filename().string().size() > 18 &&
          e.path().filename().string().find("_connectivity.json") != std::string::npos)
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error(p.string(), "no *_connectivity.json files");
    for (const auto& f : files) {
      sim::GraphSidecar side;
      const sim::NavGraph g = sim::readConnectivity(f, &side);
      printStats(g, side);
      nodes += std::size_t(g.size()), edges += g.edges().size(), ++graphs;
    }
    std::printf("total: %zu graphs, %zu nodes, %zu edges\n", graphs, nodes, edges);
    return;
  }
  if (!fs::exists(p)) throw Error(p.string(), "no such file");
  sim::GraphSidecar side;
  printStats(sim::readConnectivity(p, &side), side);
}

void runBuild(const GraphOptions& o, const GraphFlags& flags) {
  assets::ImportOptions io;
  io.up = o.up;
  io.scale = o.scale;
  // Stages: import, the builder's (spots, roadmap, nodes, edges), writing.
  Progress progress("graph", std::size_t(sim::kGraphStageCount + 2), isatty(2));
  progress.setStatus("import");
  const assets::Scene scene = assets::loadScene(o.scene, io);
  const sim::GraphBuilderConfig cfg = graphSettings(o, flags);
  progress.tick();
  progress.setStatus(sim::kGraphStages[0]);
  sim::GraphBuildReport rep;
  int stage = 0;
  const sim::NavGraph g = sim::buildNavGraph(scene, cfg, &rep, nullptr, [&](const char*) {
    ++stage;
    progress.setStatus(stage < sim::kGraphStageCount ? sim::kGraphStages[stage] : "write");
    progress.tick();
  });
  const fs::path out = o.out;
  sim::GraphSidecar side = sim::makeSidecar(scene, cfg);
  side.units = sim::unitStats(scene, g, sim::findDwellings(scene));
  sim::writeGraph(g, out, side);
  writeJsonAtomic(out / (g.scan() + "_report.json"), rep.toJson());
  if (o.image) render::writePngRGB(out / (g.scan() + "_graph.png"), sim::drawGraph(scene, g));
  nlohmann::json used = cfg.toJson();
  used["scene"] = o.scene;
  used["up"] = o.up;
  used["scale"] = o.scale;
  used["out"] = o.out;
  writeConfig(out, "graph", used);
  progress.tick();
  progress.finish();
  std::printf(
      "%s: %d nodes, %d edges, mean edge %.2f m, mean degree %.2f, %d component(s), %zu level(s), "
      "walkable %.1f m2, %.2f s\n",
      g.scan().c_str(), g.size(), int(g.edges().size()), g.meanEdgeLength(), g.meanDegree(), g.componentCount(),
      rep.levels.size(), rep.walkable_area, rep.seconds_total);
  if (!scene.regions.empty())
    std::printf("rooms covered %zu/%zu\n", scene.regions.size() - rep.rooms_without_nodes.size(), scene.regions.size());
  std::printf("wrote %s\n", sim::connectivityPath(out, g.scan()).string().c_str());
}

}  // namespace

void addGraphCommand(CLI::App& app) {
  auto o = std::make_shared<GraphOptions>();
  CLI::App* cmd = app.add_subcommand("graph",
                                     "Extract a Matterport-like nav graph from a mesh (--scene), or print a "
                                     "graph's statistics (--stats)");
  auto* scene = cmd->add_option("--scene", o->scene, "mesh file to extract a graph from");
  auto* stats = cmd->add_option("--stats", o->stats, "a <scan>_connectivity.json (or a directory of them) to describe");
  scene->excludes(stats);
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
  cmd->add_option("--scan", o->scan,
                  "scan name (default: the house folder's name for DIR/NAME/house.glb, else the mesh file's stem)");
  auto flags = std::make_shared<GraphFlags>(*cmd, sim::GraphBuilderConfig{});
  cmd->add_option("--up", o->up, "up axis of the mesh: auto, y or z")
      ->check(CLI::IsMember({"auto", "y", "z"}))
      ->capture_default_str();
  cmd->add_option("--scale", o->scale, "multiply positions (0.01 for centimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("!--no-image", o->image, "do not draw <scan>_graph.png");
  cmd->callback([o, flags] {
    if (o->stats.empty() && o->scene.empty()) throw CLI::RequiredError("--scene or --stats");
    if (!o->stats.empty())
      runStats(*o);
    else
      runBuild(*o, *flags);
  });
}

}  // namespace emnav::tools
