#include "sim/eval/baseline.h"

#include "assets/core/error.h"
#include "sim/eval/metrics.h"
#include "sim/nav/nav_graph.h"

#include <cmath>
#include <random>

namespace emnav::sim {

Baseline parseBaseline(const std::string& name) {
  if (name == "stop") return Baseline::kStop;
  if (name == "shortest") return Baseline::kShortest;
  if (name == "reference") return Baseline::kReference;
  if (name == "random") return Baseline::kRandom;
  throw Error("--baseline", "expected shortest, reference, random or stop, got '" + name + "'");
}

const char* baselineName(Baseline b) {
  switch (b) {
    case Baseline::kStop: return "stop";
    case Baseline::kShortest: return "shortest";
    case Baseline::kReference: return "reference";
    case Baseline::kRandom: return "random";
  }
  return "?";
}

namespace {

constexpr double kStep = M_PI / 6.0;  // one 30-degree turn

double wrap2pi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0 ? a + 2.0 * M_PI : a;
}

// The neighbour a MatterSim agent facing `heading` reaches with navigableLocations[1]: the
// one nearest the view centre among those inside the field of view; -1 if none.
int forwardNeighbor(const NavGraph& g, int v, double heading, const BaselineConfig& cfg) {
  const double half_v = cfg.vfov / 2.0;
  const double half_h = std::atan(std::tan(half_v) * cfg.aspect);
  int best = -1;
  double best_angle = 1e9;
  for (const auto& n : g.neighbors(v)) {
    const double dh = wrapAngle(float(g.heading(v, n.node) - heading));
    const double de = g.elevation(v, n.node);
    if (std::abs(dh) > half_h || std::abs(de) > half_v) continue;
    const double angle = std::sqrt(dh * dh + de * de);
    if (angle < best_angle) best_angle = angle, best = n.node;
  }
  return best;
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + i + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

Prediction runBaseline(Baseline b, const Task& task, const NavGraph& g, std::size_t episode_index,
                       const BaselineConfig& cfg) {
  Prediction p;
  p.instr_id = task.id;
  int v = g.index(task.start);
  double heading = task.heading;
  p.trajectory.push_back({task.start, heading, 0.0});
  auto record = [&] { p.trajectory.push_back({g.node(v).id, heading, 0.0}); };
  auto walk = [&](const std::vector<int>& path) {
    for (int next : path) {
      if (next == v) continue;
      heading = g.heading(v, next);
      record();  // turn to face it
      v = next;
      record();  // and step
    }
  };
  switch (b) {
    case Baseline::kStop: break;
    case Baseline::kShortest: {
      int goal = g.index(task.path.back());
      if (task.kind == TaskKind::kNDH && !task.goal_region.empty()) goal = g.nearestAlongGraph(v, task.goal_region);
      walk(g.shortestPath(v, goal));
      break;
    }
    case Baseline::kReference: {
      std::vector<int> path;
      for (const std::string& id : task.path) path.push_back(g.index(id));
      walk(path);
      break;
    }
    case Baseline::kRandom: {
      std::mt19937_64 rng(mix(cfg.seed, episode_index));
      int turns = int(std::uniform_int_distribution<int>(0, 11)(rng));  // R2R: steps in range(-11, 1)
      int moved = 0;
      for (int t = 0; t < cfg.max_actions && moved < cfg.forward_steps; ++t) {
        if (turns > 0) {
          heading = wrap2pi(heading + kStep);
          --turns;
          record();
          continue;
        }
        const int next = forwardNeighbor(g, v, heading, cfg);
        if (next < 0) {
          heading = wrap2pi(heading + kStep);
        } else {
          v = next;
          ++moved;
        }
        record();
      }
      break;
    }
  }
  return p;
}

std::vector<Prediction> runBaseline(Baseline b, const std::vector<Task>& tasks, const GraphMap& graphs,
                                    const BaselineConfig& cfg) {
  std::vector<Prediction> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    auto it = graphs.find(tasks[i].scan);
    if (it == graphs.end()) throw Error("episode " + tasks[i].id + ": no graph for scan '" + tasks[i].scan + "'");
    out.push_back(runBaseline(b, tasks[i], *it->second, i, cfg));
  }
  return out;
}

}  // namespace emnav::sim
