#include "sim/tasks/task.h"

#include "sim/tasks/ndh_text.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "sim/nav/nav_graph.h"

#include <algorithm>

namespace emnav::sim {

const char* taskKindName(TaskKind k) { return k == TaskKind::kVLN ? "vln" : "ndh"; }

NdhPath parseNdhPath(const std::string& name) {
  if (name == "planner" || name == "planner_path") return NdhPath::kPlanner;
  if (name == "player" || name == "player_path") return NdhPath::kPlayer;
  if (name == "trusted" || name == "trusted_path") return NdhPath::kTrusted;
  throw Error("--ndh-path", "expected planner, player or trusted, got '" + name + "'");
}

std::vector<Task> tasksFromR2R(const std::vector<R2REntry>& entries) {
  std::vector<Task> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    for (std::size_t k = 0; k < e.instructions.size(); ++k) {
      Task t;
      t.kind = TaskKind::kVLN;
      t.id = std::to_string(e.path_id) + "_" + std::to_string(k);
      t.scan = e.scan;
      t.start = e.path.front();
      t.heading = e.heading;
      t.instruction = e.instructions[k];
      t.path = e.path;
      t.goal_region = {e.path.back()};
      t.source_entry = i;
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::vector<Task> tasksFromNdh(const std::vector<NdhEntry>& entries, NdhPath ref) {
  std::vector<Task> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    Task t;
    t.kind = TaskKind::kNDH;
    t.id = std::to_string(e.inst_idx);
    t.scan = e.scan;
    switch (ref) {
      case NdhPath::kPlanner: t.path = e.planner_path; break;
      case NdhPath::kPlayer: t.path = e.player_path; break;
      case NdhPath::kTrusted: {
        // CVDN eval.py: trust the player when it passed the planner's goal.
        const auto& goal = e.planner_path.back();
        bool passes = false;
        for (std::size_t k = 1; k < e.player_path.size(); ++k) passes = passes || e.player_path[k] == goal;
        t.path = passes ? e.player_path : e.planner_path;
        break;
      }
    }
    t.start = t.path.front();
    t.heading = e.start_pano.heading;
    t.target = e.target;
    t.dialog = e.dialog_history;
    t.instruction = ndhInstructionText(e.target, e.dialog_history);
    t.goal_region = e.end_panos;
    t.planner_path = e.planner_path;
    t.player_path = e.player_path;
    t.nav_history = e.nav_history;
    t.source_entry = i;
    out.push_back(std::move(t));
  }
  return out;
}

void useGoalRoomPaths(std::vector<Task>& tasks, const std::map<std::string, std::shared_ptr<const NavGraph>>& graphs) {
  for (auto& t : tasks) {
    if (t.kind != TaskKind::kNDH || t.goal_region.empty()) continue;
    auto it = graphs.find(t.scan);
    if (it == graphs.end()) throw Error("task " + t.id, "no nav graph for scan '" + t.scan + "'");
    const NavGraph& g = *it->second;
    const auto& region = t.goal_region;
    const auto& player = t.player_path;
    bool walk = !player.empty() && player.front() == t.start &&
                std::find(region.begin(), region.end(), player.back()) != region.end();
    for (std::size_t k = 1; walk && k < player.size(); ++k)
      walk = g.adjacent(g.index(player[k - 1]), g.index(player[k]));
    if (walk) {
      t.path = player;
      continue;
    }
    t.path = g.shortestPath(t.start, g.node(g.nearestAlongGraph(g.index(t.start), region)).id);
  }
}

TaskFile loadTaskFile(const std::filesystem::path& file, NdhPath ref) {
  const nlohmann::json doc = readJson(file);
  TaskFile tf;
  tf.file = file.string();
  if (!doc.is_array()) throw Error(tf.file, "expected a JSON list of R2R or NDH entries");
  // The format is decided by the first entry; an empty file is an (empty) R2R file.
  if (!doc.empty() && doc[0].is_object() && doc[0].contains("inst_idx") && !doc[0].contains("path_id")) {
    tf.kind = TaskKind::kNDH;
    tf.ndh = parseNdh(doc, tf.file);
    tf.tasks = tasksFromNdh(tf.ndh, ref);
  } else {
    tf.kind = TaskKind::kVLN;
    tf.r2r = parseR2R(doc, tf.file);
    tf.tasks = tasksFromR2R(tf.r2r);
  }
  return tf;
}

namespace {

struct Checker {
  const std::string& file;
  std::size_t entry;
  const NavGraph& g;

  std::string where(const std::string& field) const {
    return file + ": entry " + std::to_string(entry) + ": field '" + field + "'";
  }
  int node(const std::string& field, const std::string& id) const {
    const int i = g.find(id);
    if (i < 0) throw Error(where(field) + ": viewpoint '" + id + "' is not in the graph of scan " + g.scan());
    return i;
  }
  void path(const std::string& field, const std::vector<std::string>& p, bool edges) const {
    int prev = -1;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const int cur = node(field, p[k]);
      if (edges && prev >= 0 && prev != cur && !g.adjacent(prev, cur))
        throw Error(where(field) + ": viewpoints " + std::to_string(k - 1) + " ('" + p[k - 1] + "') and " +
                    std::to_string(k) + " ('" + p[k] + "') are not adjacent in the graph of scan " + g.scan());
      prev = cur;
    }
  }
};

const NavGraph& graphFor(const GraphMap& graphs, const std::string& file, std::size_t entry, const std::string& scan) {
  auto it = graphs.find(scan);
  if (it == graphs.end() || !it->second)
    throw Error(file + ": entry " + std::to_string(entry) + ": field 'scan': no graph for scan '" + scan + "'");
  return *it->second;
}

}  // namespace

void validateTaskFile(const TaskFile& tf, const GraphMap& graphs, bool check_edges) {
  for (std::size_t i = 0; i < tf.r2r.size(); ++i) {
    const auto& e = tf.r2r[i];
    Checker c{tf.file, i, graphFor(graphs, tf.file, i, e.scan)};
    c.path("path", e.path, check_edges);
  }
  for (std::size_t i = 0; i < tf.ndh.size(); ++i) {
    const auto& e = tf.ndh[i];
    Checker c{tf.file, i, graphFor(graphs, tf.file, i, e.scan)};
    c.path("planner_path", e.planner_path, check_edges);
    c.path("player_path", e.player_path, check_edges);
    c.path("nav_history", e.nav_history, check_edges);
    c.path("end_panos", e.end_panos, false);
    c.node("start_pano.pano", e.start_pano.pano);
  }
}

}  // namespace emnav::sim
