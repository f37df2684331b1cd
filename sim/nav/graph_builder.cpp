#include "sim/nav/graph_builder.h"

#include "assets/core/error.h"

#include "sim/nav/graph_stages.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <set>

namespace emnav::sim {

nlohmann::json GraphBuilderConfig::toJson() const { return fieldsToJson(*this); }

nlohmann::json GraphBuildReport::toJson() const {
  return {{"spots", spots},
          {"passage_spots", passage_spots},
          {"indoor", indoor},
          {"roadmap_vertices", roadmap_vertices},
          {"roadmap_edges", roadmap_edges},
          {"dropped_vertices", dropped_vertices},
          {"levels", levels},
          {"level_area_m2", level_area},
          {"walkable_area_m2", walkable_area},
          {"nodes", nodes},
          {"edges", edges},
          {"components", components},
          {"door_nodes", door_nodes},
          {"room_seed_nodes", room_seed_nodes},
          {"repair_nodes", repair_nodes},
          {"rooms_without_nodes", rooms_without_nodes},
          {"warnings", warnings},
          {"seconds",
           {{"spots", seconds_spots},
            {"roadmap", seconds_roadmap},
            {"nodes", seconds_nodes},
            {"edges", seconds_edges},
            {"total", seconds_total}}},
          {"contact_tests", contact_tests}};
}

GraphSidecar makeSidecar(const assets::Scene& scene, const GraphBuilderConfig& cfg) {
  GraphSidecar s;
  s.scene = scene.source;
  s.params = cfg.toJson();
  for (const auto& r : scene.regions) s.rooms.push_back({r.id, r.name, r.label, r.level});
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void checkConfig(const GraphBuilderConfig& cfg) {
  checkFields(cfg, "graph builder");  // each field's range and choices, from the field list
  if (cfg.max_edge < cfg.spacing)
    throw Error("graph builder: max_edge (" + std::to_string(cfg.max_edge) + ") must be at least spacing (" +
                std::to_string(cfg.spacing) + ")");
}

// Walkable floor of the kept roadmap, in all and per level; an error when there is none (only
// scattered spots: under door lintels of a mesh without ceilings, on furniture), which an
// empty graph would hide.
void measureFloor(const assets::Scene& scene, const PhysicsWorld& world, const GraphBuilderConfig& cfg,
                  const StandingSpots& found, const Roadmap& rm, GraphBuildReport& rep) {
  const float cell_area = cfg.sample_spacing * cfg.sample_spacing;
  std::vector<std::vector<Vec3>> on_level(std::max<std::size_t>(rep.levels.size(), 1));
  for (std::size_t v = 0; v < rm.p.size(); ++v)
    if (rm.kept[v])
      on_level[rep.levels.empty() ? 0 : std::size_t(levelOf(rep.levels, rm.p[v].z(), cfg.body.max_step))].push_back(
          rm.p[v]);
  rep.level_area.assign(rep.levels.size(), 0.0);
  for (std::size_t l = 0; l < on_level.size(); ++l) {
    const double a = floorAreaOf(on_level[l], cell_area);
    rep.walkable_area += a;
    if (l < rep.level_area.size()) rep.level_area[l] = a;
  }
  if (rep.walkable_area > 0) return;
  std::string hint = "";
  const std::size_t building =
      found.indoor == "ceiling" ? countBuildingSpots(scene, world, found.candidates) : found.in_building;
  if (found.indoor == "ceiling" && building > 2 * found.with_ceiling)
    hint = "; " + std::to_string(building) + " spots lie inside the building without a ceiling: try --indoor building";
  throw Error(scene.source, "no walkable floor found for the agent (radius " + std::to_string(cfg.body.radius) +
                                " m): " + std::to_string(found.spots.size()) + " standing spots by the '" +
                                found.indoor + "' rule (" + std::to_string(found.with_ceiling) +
                                " under a ceiling), but no connected floor of " +
                                std::to_string(cfg.min_island_area).substr(0, 4) + " m² on a level of " +
                                std::to_string(cfg.min_level_area).substr(0, 4) + " m²" + hint);
}

// Rooms without a node and islands cut off from the main graph, as warnings.
void reportProblems(const assets::Scene& scene, const NavGraph& g, GraphBuildReport& rep,
                    const std::function<void(const std::string&)>& warn) {
  for (const auto& r : scene.regions) {
    bool has = false;
    for (const auto& n : g.nodes()) has |= n.room == r.id;
    if (!has) {
      rep.rooms_without_nodes.push_back(r.id);
      warn("room '" + r.name + "' (" + r.label + ", region " + std::to_string(r.id) +
           ") has no node: no walkable floor for the agent in it");
    }
  }
  if (g.componentCount() <= 1) return;
  std::vector<int> count(std::size_t(g.componentCount()), 0);
  for (int i = 0; i < g.size(); ++i) ++count[std::size_t(g.component(i))];
  const int main = int(std::max_element(count.begin(), count.end()) - count.begin());
  for (int c = 0; c < g.componentCount(); ++c) {
    if (c == main) continue;
    std::set<std::string> rooms;
    Vec3 at = Vec3::Zero();
    for (int i = 0; i < g.size(); ++i)
      if (g.component(i) == c) {
        at = g.node(i).floorPoint();
        const int r = g.node(i).room;
        rooms.insert(r >= 0 && r < int(scene.regions.size()) ? scene.regions[std::size_t(r)].name : "no room");
      }
    std::string names;
    for (const auto& s : rooms) names += (names.empty() ? "" : ", ") + s;
    warn("disconnected island of " + std::to_string(count[std::size_t(c)]) + " node(s) in " + names + " near (" +
         std::to_string(at.x()) + ", " + std::to_string(at.y()) + ", " + std::to_string(at.z()) +
         "): not reachable from the main graph");
  }
}

}  // namespace

NavGraph buildNavGraph(const assets::Scene& scene, const GraphBuilderConfig& cfg, GraphBuildReport* report_out,
                       CollisionMeshPtr mesh, const GraphStageCallback& on_stage) {
  const auto t_start = Clock::now();
  checkConfig(cfg);
  if (!mesh) mesh = std::make_shared<const CollisionMesh>(scene, cfg.passable, cfg.furniture_boxes);
  const PhysicsWorld world(mesh, cfg.body);
  const std::string scan =
      !cfg.scan.empty()
          ? cfg.scan
          : (scene.source.empty() ? std::string("scene") : std::filesystem::path(scene.source).stem().string());
  GraphBuildReport rep;
  auto warn = [&](const std::string& w) {
    spdlog::warn("{}: {}", scan, w);
    rep.warnings.push_back(w);
  };
  auto done = [&](int stage) {
    if (on_stage) on_stage(kGraphStages[stage]);
  };
  const assets::Aabb box = mesh->bounds();
  const float cell_area = cfg.sample_spacing * cfg.sample_spacing;
  std::mt19937 rng(cfg.seed);  // the spots' jitter, then the roadmap's order

  // 1-2. Standing spots and levels.
  const StandingSpots found =
      findStandingSpots(scene, world, box, cfg.sample_spacing, cfg.indoor, rng, cfg.passage_spots);
  if (!found.warning.empty()) warn(found.warning);
  rep.indoor = found.indoor;
  rep.spots = found.spots.size();
  rep.passage_spots = found.passage;
  rep.levels = findLevels(found.spots, cell_area, cfg.min_level_area);
  rep.seconds_spots = since(t_start);
  done(0);

  // 3. Roadmap.
  const auto t_roadmap = Clock::now();
  Roadmap rm = buildRoadmap(found.spots, world, box, cfg.sample_spacing, cfg.neighbors, rng);
  rep.roadmap_vertices = rm.p.size();
  rep.roadmap_edges = rm.edges;
  rep.dropped_vertices = keepFloorComponents(rm, rep.levels, cell_area, cfg.min_island_area, cfg.body.max_step);
  measureFloor(scene, world, cfg, found, rm, rep);
  rep.seconds_roadmap = since(t_roadmap);
  done(1);

  // 4. Nodes.
  const auto t_nodes = Clock::now();
  NodeSelection sel = placeNodes(rm, scene, {cfg.spacing, cfg.cover_ratio, cfg.door_nodes});
  rep.door_nodes = sel.door_nodes;
  rep.room_seed_nodes = sel.room_seed_nodes;
  rep.seconds_nodes = since(t_nodes);
  done(2);

  // 5. Edges.
  const auto t_edges = Clock::now();
  NodeEdges edges = straightEdges(rm, sel.nodes, world, cfg.max_edge);
  rep.repair_nodes = joinComponents(rm, sel.nodes, edges, world, cfg.max_edge);
  pruneCollinear(rm, sel.nodes, edges, cfg.collinear_deg);
  rep.seconds_edges = since(t_edges);
  done(3);

  NavGraph g = assembleGraph(scan, rm, sel, edges, rep.levels, cfg.body);
  rep.nodes = g.size();
  rep.edges = int(g.edges().size());
  rep.components = g.componentCount();
  reportProblems(scene, g, rep, warn);
  rep.contact_tests = world.contactTests();
  rep.seconds_total = since(t_start);
  spdlog::debug("{}: {} spots, roadmap {} / {}, {} nodes, {} edges in {:.2f} s", scan, rep.spots, rep.roadmap_vertices,
                rep.roadmap_edges, rep.nodes, rep.edges, rep.seconds_total);
  if (report_out) *report_out = std::move(rep);
  return g;
}

}  // namespace emnav::sim
