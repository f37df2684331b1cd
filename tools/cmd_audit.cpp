// `emnav audit DIR/NAME... --graphs DIR`: how well a house folder and its nav graph hold up,
// checked apart from the builder (sim/nav/graph_audit.h): rooms and objects, for Sweet Home 3D
// imports the rooms in Home.xml and the furniture placement check, the share of indoor floor
// within 1 m of a node, edges through walls, and the graph's components with a reason for each
// island. One markdown row per house; --json FILE keeps every figure.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/importer.h"
#include "render/image_io.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/graph_audit.h"
#include "sim/nav/graph_image.h"
#include "sim/nav/layout_stats.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct AuditOptions {
  std::vector<std::string> houses;
  std::string graphs = "graphs", json, plans;
  float reach = 1.0f;
};

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

// PLANS/NAME_plans.png: each storey's graph over its plan (one panel per storey the rooms or
// the nodes stand on), nodes by component (the largest blue, islands ringed red), rooms under
// half covered outlined red.
void writePlans(const fs::path& plans, const std::string& name, const assets::Scene& scene, const sim::NavGraph& graph,
                const sim::GraphAudit& a) {
  sim::GraphImageOptions opt;
  opt.by_component = true;
  opt.marked_rooms = a.uncovered_rooms;
  for (const auto& r : scene.regions) opt.storeys.push_back(r.floor_z);
  fs::create_directories(plans);
  render::writePngRGB(plans / (name + "_plans.png"), sim::drawGraph(scene, graph, opt));
}

void runAudit(const AuditOptions& o) {
  nlohmann::json all = nlohmann::json::array();
  std::printf(
      "| house | rooms (file) | objects | footprints off (worst) | nodes | components | free floor ≤%.0f m "
      "| all floor ≤%.0f m | edges through walls |\n|---|---|---|---|---|---|---|---|---|\n",
      o.reach, o.reach);
  std::vector<std::string> notes;
  for (const auto& h : o.houses) {
    const fs::path dir(h);
    const std::string name = dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
    assets::ImportOptions io;
    io.log_warnings = false;
    const assets::Scene scene = assets::loadScene(dir / "house.glb", io);
    nlohmann::json info;
    std::error_code ec;
    if (fs::exists(dir / "house.json", ec)) info = readJson(dir / "house.json");
    const sim::NavGraph graph = sim::readConnectivity(sim::connectivityPath(o.graphs, name));
    const sim::GraphAudit a = sim::auditGraph(scene, graph, o.reach);

    std::string rooms = std::to_string(scene.regions.size()), fps = "-";
    if (info.contains("sweet_home_3d")) {
      const auto& s = info["sweet_home_3d"];
      rooms += " (" + std::to_string(s.value("rooms_in_file", 0));
      if (const int floorless = s.value("rooms_floorless", 0); floorless > 0)
        rooms += ", " + std::to_string(floorless) + " floorless";
      rooms += ")";
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%d/%d (%.1f cm)", s.value("footprints_off_by_more_than_2cm", 0),
                    s.value("footprints_checked", 0), 100.0 * s.value("footprint_worst_m", 0.0));
      fps = buf;
    }
    std::printf("| %s | %s | %zu | %s | %d | %zu | %.1f %% | %.1f %% | %zu / %zu |\n", name.c_str(), rooms.c_str(),
                scene.objects.size(), fps.c_str(), graph.size(), a.components.size(), 100.0 * a.freeCoverage(),
                100.0 * a.coverage(), a.crossings.size(), a.edges_checked);
    nlohmann::json comps = nlohmann::json::array();
    for (std::size_t c = 0; c < a.components.size(); ++c) {
      const auto& k = a.components[c];
      comps.push_back({{"nodes", k.nodes}, {"levels", k.levels}, {"rooms", k.rooms}, {"reason", k.reason}});
      if (c > 0)
        notes.push_back(name + ": island of " + std::to_string(k.nodes) + " node(s) on level(s) " + join(k.levels) +
                        ": " + k.reason);
    }
    for (const auto& r : a.uncovered_rooms) notes.push_back(name + ": room '" + r + "' is under half covered");
    if (!o.plans.empty()) writePlans(o.plans, name, scene, graph, a);
    nlohmann::json crossings = nlohmann::json::array(), other = nlohmann::json::array();
    for (const auto& x : a.crossings) {
      crossings.push_back({{"from", graph.node(x.a).id}, {"to", graph.node(x.b).id}, {"height", x.height}});
      notes.push_back(name + ": edge " + graph.node(x.a).id + " - " + graph.node(x.b).id + " crosses a wall " +
                      std::to_string(x.height).substr(0, 3) + " m above the floor");
    }
    for (const auto& x : a.other_crossings) {
      other.push_back(
          {{"from", graph.node(x.a).id}, {"to", graph.node(x.b).id}, {"height", x.height}, {"category", x.category}});
      notes.push_back(name + ": edge " + graph.node(x.a).id + " - " + graph.node(x.b).id + " passes through " +
                      x.category + " " + std::to_string(x.height).substr(0, 3) + " m above the floor");
    }
    all.push_back({{"house", name},
                   {"regions", scene.regions.size()},
                   {"objects", scene.objects.size()},
                   {"sweet_home_3d", info.value("sweet_home_3d", nlohmann::json())},
                   {"nodes", graph.size()},
                   {"edges", a.edges_checked},
                   {"indoor_area", a.indoor_area},
                   {"covered_area", a.covered_area},
                   {"coverage", a.coverage()},
                   {"free_area", a.free_area},
                   {"free_covered_area", a.free_covered_area},
                   {"free_coverage", a.freeCoverage()},
                   {"wall_triangles", a.wall_triangles},
                   {"edges_through_walls", crossings},
                   {"edges_through_other_geometry", other},
                   {"components", comps},
                   {"layout", sim::toJson(sim::layoutStats(scene, graph))}});
  }
  for (const auto& n : notes) std::printf("- %s\n", n.c_str());
  if (!o.json.empty()) writeJsonAtomic(o.json, all);
}

}  // namespace

void addAuditCommand(CLI::App& app) {
  auto o = std::make_shared<AuditOptions>();
  CLI::App* cmd = app.add_subcommand(
      "audit",
      "Check house folders and their nav graphs apart from the builder: rooms, objects, furniture placement "
      "(Sweet Home 3D imports), indoor floor within reach of a node, edges through walls, islands with reasons");
  cmd->add_option("houses", o->houses, "house folders DIR/NAME (house.glb, house.json)")->required();
  cmd->add_option("--graphs", o->graphs, "where NAME_connectivity.json are")->capture_default_str();
  cmd->add_option("--reach", o->reach, "a floor cell is covered within this distance of a node (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--json", o->json, "also write every figure to this JSON file");
  cmd->add_option("--plans", o->plans,
                  "also draw DIR/NAME_plans.png: each storey's graph over its plan, nodes by component (islands "
                  "ringed red), rooms under half covered outlined red");
  cmd->callback([o] { runAudit(*o); });
}

}  // namespace emnav::tools
