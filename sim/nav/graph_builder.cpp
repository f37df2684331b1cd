#include "sim/nav/graph_builder.h"

#include "assets/core/error.h"
#include "assets/room_types.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <queue>
#include <random>
#include <set>

namespace emnav::sim {

namespace ob = ompl::base;
namespace og = ompl::geometric;

nlohmann::json GraphBuilderConfig::toJson() const {
  return {{"scan", scan},
          {"spacing", spacing},
          {"cover_ratio", cover_ratio},
          {"max_edge", max_edge},
          {"sample_spacing", sample_spacing},
          {"neighbors", neighbors},
          {"seed", seed},
          {"min_level_area", min_level_area},
          {"min_island_area", min_island_area},
          {"door_nodes", door_nodes},
          {"collinear_deg", collinear_deg},
          {"indoor", indoor},
          {"passable", passable},
          {"agent",
           {{"radius", body.radius},
            {"height", body.height},
            {"camera_height", body.camera_height},
            {"max_step", body.max_step},
            {"max_slope_deg", body.max_slope_deg},
            {"sample_step", body.sample_step},
            {"stair_lift", body.stair_lift},
            {"stair_radius", body.stair_radius},
            {"stair_height", body.stair_height},
            {"foot_reach", body.foot_reach}}}};
}

nlohmann::json GraphBuildReport::toJson() const {
  return {{"spots", spots},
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

// Hands out precomputed spots in a fixed order, so PRM's roadmap depends only on the seed.
class SpotSampler : public ob::ValidStateSampler {
 public:
  SpotSampler(const ob::SpaceInformation* si, const std::vector<Vec3>* spots, const std::vector<int>* order,
              std::size_t* next)
      : ob::ValidStateSampler(si), spots_(spots), order_(order), next_(next) {
    name_ = "emnav_spots";
  }
  bool sample(ob::State* s) override {
    if (*next_ >= order_->size()) return false;
    const Vec3& p = (*spots_)[(*order_)[(*next_)++]];
    auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    v->values[0] = p.x(), v->values[1] = p.y(), v->values[2] = p.z();
    return true;
  }
  bool sampleNear(ob::State*, const ob::State*, double) override { return false; }

 private:
  const std::vector<Vec3>* spots_;
  const std::vector<int>* order_;
  std::size_t* next_;
};

Vec3 toVec(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec3(float(v->values[0]), float(v->values[1]), float(v->values[2]));
}

class StraightMotion : public ob::MotionValidator {
 public:
  StraightMotion(const ob::SpaceInformationPtr& si, const PhysicsWorld* world, float max_len)
      : ob::MotionValidator(si), world_(world), max_len_(max_len) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Vec3 pa = toVec(a), pb = toVec(b);
    // Long links (across storeys, through walls) are left to the node graph; PRM only needs
    // local connections.
    if ((pa - pb).norm() > max_len_) return false;
    return world_->canMoveStraight(pa, pb);
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      si_->copyState(last.first, a);
      last.second = 0.0;
    }
    return ok;
  }

 private:
  const PhysicsWorld* world_;
  float max_len_;
};

struct Roadmap {
  std::vector<Vec3> p;
  std::vector<std::vector<Neighbor>> adj;
  std::vector<int> comp;
  std::vector<bool> kept;
};

std::string hexId(const std::string& scan, const Vec3& p, int index) {
  // FNV-1a over the scan, the position in mm and the index: stable, Matterport-looking ids.
  auto fnv = [](std::uint64_t h, const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
  };
  const std::string key = scan + "/" + std::to_string(std::lround(p.x() * 1000)) + "/" +
                          std::to_string(std::lround(p.y() * 1000)) + "/" + std::to_string(std::lround(p.z() * 1000)) +
                          "/" + std::to_string(index);
  const std::uint64_t h1 = fnv(1469598103934665603ull, key), h2 = fnv(0x9e3779b97f4a7c15ull, key + "#");
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h1),
                static_cast<unsigned long long>(h2));
  return buf;
}

// Multi-source Dijkstra update: dist[v] = min(dist[v], d(src, v)) over the kept roadmap,
// stopping beyond `limit`.
void relax(const Roadmap& rm, int src, std::vector<float>& dist, float limit) {
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  std::vector<float> local(rm.p.size(), kUnreachable);
  local[src] = 0.0f;
  pq.push({0.0f, src});
  while (!pq.empty()) {
    auto [d, u] = pq.top();
    pq.pop();
    if (d > local[u]) continue;
    dist[u] = std::min(dist[u], d);
    for (const auto& nb : rm.adj[u]) {
      const float nd = d + nb.length;
      if (nd < local[nb.node] && nd <= limit && rm.kept[nb.node]) {
        local[nb.node] = nd;
        pq.push({nd, nb.node});
      }
    }
  }
}

}  // namespace

NavGraph buildNavGraph(const assets::Scene& scene, const GraphBuilderConfig& cfg, GraphBuildReport* report_out,
                       CollisionMeshPtr mesh, const GraphStageCallback& on_stage) {
  auto stageDone = [&](int k) {
    if (on_stage) on_stage(kGraphStages[k]);
  };
  const auto t_start = Clock::now();
  GraphBuildReport rep;
  if (cfg.spacing <= 0 || cfg.max_edge <= 0 || cfg.sample_spacing <= 0)
    throw Error("graph builder: spacing, max_edge and sample_spacing must be positive");
  if (cfg.max_edge < cfg.spacing)
    throw Error("graph builder: max_edge (" + std::to_string(cfg.max_edge) + ") must be at least spacing (" +
                std::to_string(cfg.spacing) + ")");
  if (!mesh) mesh = std::make_shared<const CollisionMesh>(scene, cfg.passable);
  PhysicsWorld world(mesh, cfg.body);
  const AgentBody& body = cfg.body;
  const std::string scan =
      !cfg.scan.empty()
          ? cfg.scan
          : (scene.source.empty() ? std::string("scene") : std::filesystem::path(scene.source).stem().string());
  auto warn = [&](const std::string& w) {
    spdlog::warn("{}: {}", scan, w);
    rep.warnings.push_back(w);
  };

  // 1. Standing spots on a jittered grid of columns.
  const assets::Aabb box = mesh->bounds();
  const float cs = cfg.sample_spacing;
  const float min_nz = std::cos(body.max_slope_deg * float(M_PI) / 180.0f);
  std::mt19937 rng(cfg.seed);
  std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
  if (cfg.indoor != "auto" && cfg.indoor != "ceiling" && cfg.indoor != "building" && cfg.indoor != "any")
    throw Error("graph builder: indoor must be auto, ceiling, building or any, got '" + cfg.indoor + "'");
  // Every spot where the agent stands and fits, with what makes it indoors; the rule then
  // picks among them (in scan order, so that the roadmap's sampling is the same).
  struct Candidate {
    Vec3 p;
    bool ceiling, building;
  };
  std::vector<Candidate> candidates;
  std::size_t upward = 0, low_headroom = 0, no_fit = 0;
  auto enclosed = [&](const Vec3& p) {
    const int region = scene.regionAt(p + Vec3(0, 0, 0.5f));
    if (region >= 0) {
      const assets::RoomType* t = assets::roomTypeOfLabel(scene.regions[std::size_t(region)].label);
      return !(t && t->outdoor);
    }
    int hits = 0;
    const Vec3 eye = p + Vec3(0, 0, 1.0f);
    for (int k = 0; k < 16; ++k) {
      const float a = float(k) * float(M_PI) / 8.0f;
      hits += world.ray(eye, eye + 50.0f * Vec3(std::cos(a), std::sin(a), 0)).has_value();
    }
    return hits >= 12;
  };
  const bool weighs_building = cfg.indoor == "auto" || cfg.indoor == "building";
  const int nx = std::max(1, int(std::ceil((box.max.x() - box.min.x()) / cs)));
  const int ny = std::max(1, int(std::ceil((box.max.y() - box.min.y()) / cs)));
  const float top = box.max.z() + 0.5f, bottom = box.min.z() - 0.5f;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = box.min.x() + (float(i) + jitter(rng)) * cs;
      const float y = box.min.y() + (float(j) + jitter(rng)) * cs;
      float z = top;
      for (int layer = 0; layer < 64 && z > bottom; ++layer) {
        auto h = world.ray(Vec3(x, y, z), Vec3(x, y, bottom));
        if (!h) break;
        z = h->point.z() - 0.02f;
        if (h->normal.z() < min_nz) continue;
        ++upward;
        const Vec3 p = h->point;
        auto up = world.ray(p + Vec3(0, 0, 0.02f), p + Vec3(0, 0, 30.0f));
        if (up && up->point.z() - p.z() < body.height) {
          ++low_headroom;
          continue;
        }
        if (!world.fits(p) && !world.fitsOnStair(p)) {
          ++no_fit;
          continue;
        }
        const bool ceiling = up.has_value();
        // The 16 enclosure rays only where the rule can use them ("ceiling" and "any" spots
        // need none; a failed "ceiling" build counts them for its hint below).
        candidates.push_back({p, ceiling, ceiling || (weighs_building && enclosed(p))});
      }
    }
  std::size_t with_ceiling = 0, in_building = 0;
  for (const auto& c : candidates) with_ceiling += c.ceiling, in_building += c.building;
  // For the message of a "ceiling" build that finds no floor: the spots indoors by the building.
  auto buildingSpots = [&] {
    std::size_t n = 0;
    for (const auto& c : candidates) n += c.ceiling || enclosed(c.p);
    return n;
  };
  rep.indoor = cfg.indoor != "auto" ? cfg.indoor : (2 * with_ceiling >= in_building ? "ceiling" : "building");
  if (cfg.indoor == "auto" && rep.indoor == "building")
    warn("only " + std::to_string(with_ceiling) + " of " + std::to_string(in_building) +
         " indoor spots have a ceiling above them (a mesh without ceilings?): indoors is what the building encloses");
  std::vector<Vec3> spots;
  for (const auto& c : candidates)
    if (rep.indoor == "any" || (rep.indoor == "ceiling" ? c.ceiling : c.building)) spots.push_back(c.p);
  rep.spots = spots.size();
  if (spots.empty()) {
    // Say why, with the figures, and what to try.
    std::string why = std::to_string(nx * ny) + " columns: ";
    if (upward == 0) {
      why += "no upward surface at all (is the mesh's up axis right? try --up y or --up z)";
    } else {
      why += std::to_string(upward) + " upward surfaces, " + std::to_string(low_headroom) + " with less than " +
             std::to_string(body.height).substr(0, 4) + " m headroom, " + std::to_string(no_fit) +
             " where the agent does not fit";
      if (no_fit > upward / 2) why += " (a narrower agent: --radius)";
      if (!candidates.empty())
        why += ", " + std::to_string(candidates.size()) + " standing spots of which none is indoors by the '" +
               rep.indoor + "' rule (" + std::to_string(with_ceiling) + " under a ceiling; try --indoor " +
               (rep.indoor == "ceiling" ? "building" : "any") + ")";
    }
    throw Error(scene.source, "no walkable floor found for the agent (radius " + std::to_string(body.radius) +
                                  " m, height " + std::to_string(body.height) + " m): " + why);
  }
  // 2. Levels: clusters of spot heights (gaps < 5 cm), large enough in area.
  const float cell_area = cs * cs;
  {
    std::vector<float> zs;
    for (const auto& p : spots) zs.push_back(p.z());
    std::sort(zs.begin(), zs.end());
    // Clusters; a level also needs a quarter of the largest cluster's area, so that beds
    // and tables of equal height across rooms do not add up to a floor.
    std::vector<std::pair<float, std::size_t>> clusters;  // median z, spots
    std::size_t s = 0, largest = 0;
    for (std::size_t k = 1; k <= zs.size(); ++k)
      if (k == zs.size() || zs[k] - zs[k - 1] > 0.05f) {
        clusters.push_back({zs[s + (k - s) / 2], k - s});
        largest = std::max(largest, k - s);
        s = k;
      }
    for (const auto& [z, count] : clusters)
      if (float(count) * cell_area >= cfg.min_level_area && 4 * count >= largest) rep.levels.push_back(z);
  }
  auto levelOf = [&](float z) {
    int best = 0;
    for (int l = 0; l < int(rep.levels.size()); ++l)
      if (rep.levels[l] <= z + body.max_step) best = l;
    return best;
  };
  auto onLevel = [&](float z) {
    for (float l : rep.levels)
      if (std::abs(z - l) <= body.max_step) return true;
    return false;
  };
  rep.seconds_spots = since(t_start);
  stageDone(0);

  // 3. PRM roadmap over the spots.
  const auto t_roadmap = Clock::now();
  Roadmap rm;
  {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds bounds(3);
    bounds.setLow(0, box.min.x() - 1), bounds.setHigh(0, box.max.x() + 1);
    bounds.setLow(1, box.min.y() - 1), bounds.setHigh(1, box.max.y() + 1);
    bounds.setLow(2, box.min.z() - 1), bounds.setHigh(2, box.max.z() + 1);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([&](const ob::State* s) {
      const Vec3 p = toVec(s);
      auto f = world.floorBelow(p + Vec3(0, 0, 0.05f), 0.1f);
      return f && (world.fits(p) || world.fitsOnStair(p));
    });
    const float link = std::max(3.0f * cs, 2.5f * body.sample_step);
    si->setMotionValidator(std::make_shared<StraightMotion>(si, &world, link));
    std::vector<int> order(spots.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::size_t next = 0;
    si->setValidStateSamplerAllocator([&](const ob::SpaceInformation* s) -> ob::ValidStateSamplerPtr {
      return std::make_shared<SpotSampler>(s, &spots, &order, &next);
    });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    og::PRM prm(si);
    prm.setProblemDefinition(pdef);
    prm.setMaxNearestNeighbors(cfg.neighbors);
    prm.setup();
    prm.growRoadmap(ob::PlannerTerminationCondition([&] { return next >= order.size(); }));
    ob::PlannerData pd(si);
    prm.getPlannerData(pd);
    const unsigned nv = pd.numVertices();
    rm.p.resize(nv);
    rm.adj.resize(nv);
    for (unsigned v = 0; v < nv; ++v) rm.p[v] = toVec(pd.getVertex(v).getState());
    std::set<std::pair<int, int>> seen;
    for (unsigned v = 0; v < nv; ++v) {
      std::vector<unsigned> out;
      pd.getEdges(v, out);
      for (unsigned w : out) {
        const int a = int(std::min(v, w)), b = int(std::max(v, w));
        if (a == b || !seen.emplace(a, b).second) continue;
        const float len = (rm.p[a] - rm.p[b]).norm();
        rm.adj[a].push_back({b, len});
        rm.adj[b].push_back({a, len});
      }
    }
    rep.roadmap_vertices = nv;
    rep.roadmap_edges = seen.size();
  }
  // Components; keep those large enough and standing on a level.
  const int nv = int(rm.p.size());
  rm.comp.assign(nv, -1);
  rm.kept.assign(nv, false);
  int ncomp = 0;
  for (int s = 0; s < nv; ++s) {
    if (rm.comp[s] >= 0) continue;
    std::vector<int> members{s};
    rm.comp[s] = ncomp;
    for (std::size_t k = 0; k < members.size(); ++k)
      for (const auto& nb : rm.adj[members[k]])
        if (rm.comp[nb.node] < 0) rm.comp[nb.node] = ncomp, members.push_back(nb.node);
    int on_level = 0;
    for (int m : members) on_level += onLevel(rm.p[m].z());
    const bool keep = float(members.size()) * cell_area >= cfg.min_island_area && on_level * 2 >= int(members.size());
    for (int m : members) rm.kept[m] = keep;
    if (!keep) rep.dropped_vertices += members.size();
    ++ncomp;
  }
  rep.level_area.assign(rep.levels.size(), 0.0);
  for (int v = 0; v < nv; ++v)
    if (rm.kept[v]) {
      rep.walkable_area += cell_area;
      if (!rep.levels.empty()) rep.level_area[levelOf(rm.p[v].z())] += cell_area;
    }
  if (rep.walkable_area <= 0) {
    // Spots, but only scattered ones (under door lintels of a mesh without ceilings, on
    // furniture): an empty graph would hide why.
    std::string hint = "";
    const std::size_t building = rep.indoor == "ceiling" ? buildingSpots() : in_building;
    if (rep.indoor == "ceiling" && building > 2 * with_ceiling)
      hint =
          "; " + std::to_string(building) + " spots lie inside the building without a ceiling: try --indoor building";
    throw Error(scene.source, "no walkable floor found for the agent (radius " + std::to_string(body.radius) + " m): " +
                                  std::to_string(spots.size()) + " standing spots by the '" + rep.indoor + "' rule (" +
                                  std::to_string(with_ceiling) + " under a ceiling), but no connected floor of " +
                                  std::to_string(cfg.min_island_area).substr(0, 4) + " m² on a level of " +
                                  std::to_string(cfg.min_level_area).substr(0, 4) + " m²" + hint);
  }
  rep.seconds_roadmap = since(t_roadmap);
  stageDone(1);

  // 4. Nodes.
  const auto t_nodes = Clock::now();
  std::vector<int> room(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (rm.kept[v]) room[v] = scene.regionAt(rm.p[v] + Vec3(0, 0, 0.05f));
  std::vector<int> nodes;  // roadmap vertex per node
  std::vector<float> dist(nv, kUnreachable);
  auto addNode = [&](int v) {
    nodes.push_back(v);
    relax(rm, v, dist, 3.0f * cfg.spacing);
  };
  if (cfg.door_nodes && !scene.regions.empty()) {
    // Roadmap edges whose ends lie in different rooms cross a doorway (or an open
    // boundary); cluster their midpoints per room pair and put a node at the vertex nearest
    // each cluster's centre.
    std::map<std::pair<int, int>, std::vector<std::pair<Vec3, int>>> crossings;
    for (int v = 0; v < nv; ++v)
      for (const auto& nb : rm.adj[v])
        if (v < nb.node && rm.kept[v] && room[v] != room[nb.node] && room[v] >= 0 && room[nb.node] >= 0) {
          const auto key = std::minmax(room[v], room[nb.node]);
          const Vec3 mid = 0.5f * (rm.p[v] + rm.p[nb.node]);
          crossings[key].push_back({mid, v});
          crossings[key].push_back({mid, nb.node});
        }
    for (auto& [key, list] : crossings) {
      std::vector<bool> used(list.size(), false);
      for (std::size_t s = 0; s < list.size(); ++s) {
        if (used[s]) continue;
        Vec3 c = Vec3::Zero();
        std::vector<std::size_t> members;
        for (std::size_t k = s; k < list.size(); ++k)
          if (!used[k] && (list[k].first - list[s].first).norm() < 1.0f) used[k] = true, members.push_back(k);
        for (auto k : members) c += list[k].first;
        c /= float(members.size());
        int best = -1;
        float bd = kUnreachable;
        for (auto k : members) {
          const float d = (rm.p[list[k].second] - c).norm();
          if (d < bd) bd = d, best = list[k].second;
        }
        if (best >= 0 && dist[best] > 0.5f * cfg.spacing) {
          addNode(best);
          ++rep.door_nodes;
        }
      }
    }
  }
  // A node in every room that has walkable samples: the sample nearest the room's centroid.
  for (const auto& r : scene.regions) {
    bool has = false;
    for (int v : nodes) has |= room[v] == r.id;
    if (has) continue;
    Vec3 c(0, 0, r.floor_z);
    for (const auto& q : r.polygon) c.x() += q.x() / float(r.polygon.size()), c.y() += q.y() / float(r.polygon.size());
    int best = -1;
    float bd = kUnreachable;
    for (int v = 0; v < nv; ++v)
      if (rm.kept[v] && room[v] == r.id) {
        const float d = (Eigen::Vector2f(rm.p[v].x(), rm.p[v].y()) - Eigen::Vector2f(c.x(), c.y())).norm();
        if (d < bd) bd = d, best = v;
      }
    if (best >= 0) {
      addNode(best);
      ++rep.room_seed_nodes;
    }
  }
  // Farthest-point selection in roadmap distance; unreached components come first.
  for (;;) {
    int far = -1;
    float fd = -1.0f;
    for (int v = 0; v < nv; ++v)
      if (rm.kept[v] && dist[v] > fd) fd = dist[v], far = v;
    if (far < 0 || fd < cfg.cover_ratio * cfg.spacing) break;
    addNode(far);
  }
  rep.seconds_nodes = since(t_nodes);
  stageDone(2);

  // 5. Edges.
  const auto t_edges = Clock::now();
  std::set<std::pair<int, int>> edges;  // node indices
  auto tryEdge = [&](int a, int b) {
    const Vec3 &pa = rm.p[nodes[a]], &pb = rm.p[nodes[b]];
    if ((pa - pb).norm() > cfg.max_edge) return false;
    if (world.canMoveStraight(pa, pb) && world.canMoveStraight(pb, pa)) {
      edges.emplace(std::min(a, b), std::max(a, b));
      return true;
    }
    return false;
  };
  for (int a = 0; a < int(nodes.size()); ++a)
    for (int b = a + 1; b < int(nodes.size()); ++b) tryEdge(a, b);
  // Join node components that the roadmap connects: walk the roadmap path between them and
  // insert nodes where a straight move no longer reaches.
  std::vector<int> node_of(nv, -1);
  for (int k = 0; k < int(nodes.size()); ++k) node_of[nodes[k]] = k;
  auto nodeComponents = [&]() {
    std::vector<int> c(nodes.size(), -1);
    std::vector<std::vector<int>> adj(nodes.size());
    for (auto [a, b] : edges) adj[a].push_back(b), adj[b].push_back(a);
    int n = 0;
    for (int s = 0; s < int(nodes.size()); ++s) {
      if (c[s] >= 0) continue;
      std::vector<int> st{s};
      c[s] = n;
      while (!st.empty()) {
        int u = st.back();
        st.pop_back();
        for (int w : adj[u])
          if (c[w] < 0) c[w] = n, st.push_back(w);
      }
      ++n;
    }
    return c;
  };
  for (int guard = 0; guard < 1000; ++guard) {
    const std::vector<int> nc = nodeComponents();
    // Find a roadmap component holding nodes of two node components.
    int src_comp = -1;
    std::map<int, int> first_nc;  // roadmap comp -> node comp seen first
    for (int k = 0; k < int(nodes.size()) && src_comp < 0; ++k) {
      const int rc = rm.comp[nodes[k]];
      auto it = first_nc.find(rc);
      if (it == first_nc.end())
        first_nc.emplace(rc, nc[k]);
      else if (it->second != nc[k])
        src_comp = it->second;
    }
    if (src_comp < 0) break;
    // Dijkstra from all nodes of src_comp to the nearest node of another component.
    std::vector<float> d(nv, kUnreachable);
    std::vector<int> prev(nv, -1);
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    for (int k = 0; k < int(nodes.size()); ++k)
      if (nc[k] == src_comp) d[nodes[k]] = 0, pq.push({0.0f, nodes[k]});
    int target = -1;
    while (!pq.empty()) {
      auto [du, u] = pq.top();
      pq.pop();
      if (du > d[u]) continue;
      if (node_of[u] >= 0 && nc[node_of[u]] != src_comp) {
        target = u;
        break;
      }
      for (const auto& nb : rm.adj[u])
        if (rm.kept[nb.node] && du + nb.length < d[nb.node]) {
          d[nb.node] = du + nb.length;
          prev[nb.node] = u;
          pq.push({d[nb.node], nb.node});
        }
    }
    if (target < 0) break;
    std::vector<int> path;
    for (int u = target; u >= 0; u = prev[u]) path.push_back(u);
    std::reverse(path.begin(), path.end());
    // Greedy: from the current node, the farthest path vertex reachable in a straight move.
    const int before = int(nodes.size());
    std::size_t cur = 0;
    while (cur + 1 < path.size()) {
      std::size_t reach = cur + 1;
      for (std::size_t k = path.size() - 1; k > cur + 1; --k)
        if ((rm.p[path[k]] - rm.p[path[cur]]).norm() <= cfg.max_edge &&
            world.canMoveStraight(rm.p[path[cur]], rm.p[path[k]]) &&
            world.canMoveStraight(rm.p[path[k]], rm.p[path[cur]])) {
          reach = k;
          break;
        }
      for (std::size_t k : {cur, reach})
        if (node_of[path[k]] < 0) {
          node_of[path[k]] = int(nodes.size());
          nodes.push_back(path[k]);
          ++rep.repair_nodes;
        }
      const int a = node_of[path[cur]], b = node_of[path[reach]];
      edges.emplace(std::min(a, b), std::max(a, b));
      cur = reach;
    }
    // Connect the new nodes to their neighbours as well.
    for (int a = before; a < int(nodes.size()); ++a)
      for (int b = 0; b < int(nodes.size()); ++b)
        if (a != b && !edges.count({std::min(a, b), std::max(a, b)})) tryEdge(a, b);
  }
  // Drop near-collinear shortcuts (u-v when u-w-v goes through a node w almost on the way),
  // longest first, so that connectivity never changes.
  if (cfg.collinear_deg < 180.0f) {
    const float cos_lim = std::cos(cfg.collinear_deg * float(M_PI) / 180.0f);
    std::vector<std::set<int>> adj(nodes.size());
    for (auto [a, b] : edges) adj[a].insert(b), adj[b].insert(a);
    std::vector<std::pair<int, int>> order(edges.begin(), edges.end());
    auto len = [&](int a, int b) { return (rm.p[nodes[a]] - rm.p[nodes[b]]).norm(); };
    std::stable_sort(order.begin(), order.end(),
                     [&](const auto& x, const auto& y) { return len(x.first, x.second) > len(y.first, y.second); });
    for (auto [u, v] : order) {
      for (int w : adj[u]) {
        if (w == v || !adj[v].count(w)) continue;
        const Vec3 a = rm.p[nodes[u]] - rm.p[nodes[w]], b = rm.p[nodes[v]] - rm.p[nodes[w]];
        if (a.normalized().dot(b.normalized()) <= cos_lim) {
          adj[u].erase(v), adj[v].erase(u);
          edges.erase({std::min(u, v), std::max(u, v)});
          break;
        }
      }
    }
  }
  rep.seconds_edges = since(t_edges);
  stageDone(3);

  // The graph.
  std::vector<NavNode> out;
  for (int k = 0; k < int(nodes.size()); ++k) {
    const Vec3 f = rm.p[nodes[k]];
    NavNode n;
    n.position = f + Vec3(0, 0, body.camera_height);
    n.id = hexId(scan, n.position, k);
    n.pose = cameraPose(n.position);
    n.height = body.camera_height;
    n.floor = levelOf(f.z());
    n.room = room[nodes[k]];
    out.push_back(std::move(n));
  }
  NavGraph g(scan, std::move(out), std::vector<std::pair<int, int>>(edges.begin(), edges.end()));

  // Report and warnings.
  rep.nodes = g.size();
  rep.edges = int(g.edges().size());
  rep.components = g.componentCount();
  for (const auto& r : scene.regions) {
    bool has = false;
    for (const auto& n : g.nodes()) has |= n.room == r.id;
    if (!has) {
      rep.rooms_without_nodes.push_back(r.id);
      warn("room '" + r.name + "' (" + r.label + ", region " + std::to_string(r.id) +
           ") has no node: no walkable floor for the agent in it");
    }
  }
  if (g.componentCount() > 1) {
    std::vector<int> count(g.componentCount(), 0);
    for (int i = 0; i < g.size(); ++i) ++count[g.component(i)];
    const int main = int(std::max_element(count.begin(), count.end()) - count.begin());
    for (int c = 0; c < g.componentCount(); ++c) {
      if (c == main) continue;
      std::set<std::string> rooms;
      Vec3 at = Vec3::Zero();
      for (int i = 0; i < g.size(); ++i)
        if (g.component(i) == c) {
          at = g.node(i).floorPoint();
          const int r = g.node(i).room;
          rooms.insert(r >= 0 && r < int(scene.regions.size()) ? scene.regions[r].name : "no room");
        }
      std::string names;
      for (const auto& s : rooms) names += (names.empty() ? "" : ", ") + s;
      warn("disconnected island of " + std::to_string(count[c]) + " node(s) in " + names + " near (" +
           std::to_string(at.x()) + ", " + std::to_string(at.y()) + ", " + std::to_string(at.z()) +
           "): not reachable from the main graph");
    }
  }
  rep.contact_tests = world.contactTests();
  rep.seconds_total = since(t_start);
  spdlog::debug("{}: {} spots, roadmap {} / {}, {} nodes, {} edges in {:.2f} s", scan, rep.spots, rep.roadmap_vertices,
                rep.roadmap_edges, rep.nodes, rep.edges, rep.seconds_total);
  if (report_out) *report_out = std::move(rep);
  return g;
}

}  // namespace emnav::sim
