// One Task notion for both tasks (DESIGN.md: "VLN and NDH as data, not as parallel code
// paths"). A Task is one episode an agent runs: a start, a text, a reference path and a goal
// region. VLN (R2R) gives one Task per instruction (id "<path_id>_<k>", as R2R's instr_id);
// NDH (CVDN) one per instance (id "<inst_idx>", as CVDN's evaluation keys it).
#pragma once

#include "sim/tasks/ndh.h"
#include "sim/tasks/r2r.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace emnav::sim {

class NavGraph;

enum class TaskKind { kVLN, kNDH };
const char* taskKindName(TaskKind k);  // "vln" | "ndh"

// Which NDH path is the reference (CVDN's `path_type`): the oracle's shortest path, the
// navigator's actual path, or "trusted" (player path if it reaches the planner's goal, else
// the planner path).
enum class NdhPath { kPlanner, kPlayer, kTrusted };
NdhPath parseNdhPath(const std::string& name);  // "planner" | "player" | "trusted"

struct Task {
  TaskKind kind = TaskKind::kVLN;
  std::string id;  // instr_id: "<path_id>_<k>" (VLN) or "<inst_idx>" (NDH)
  std::string scan;
  std::string start;                     // start viewpoint (== path.front())
  double heading = 0.0;                  // start heading, radians
  std::string instruction;               // VLN: the instruction; NDH: "<TAR> target <NAV> q <ORA> a ..."
  std::vector<std::string> path;         // reference path (R2R path; NDH per NdhPath)
  std::vector<std::string> goal_region;  // NDH end_panos; VLN: {path.back()}
  // NDH only.
  std::string target;
  std::vector<DialogTurn> dialog;
  std::vector<std::string> planner_path, player_path, nav_history;
  std::size_t source_entry = 0;  // entry index in the file it came from
};

std::vector<Task> tasksFromR2R(const std::vector<R2REntry>& entries);
std::vector<Task> tasksFromNdh(const std::vector<NdhEntry>& entries, NdhPath ref = NdhPath::kPlanner);

// Supervision to the goal room instead of CVDN's planner segment (the issue's "mixed
// supervision"): each NDH task's path becomes the navigator's path when that is a walk
// ending in the goal region, else the shortest path from the start to the nearest node of
// the goal region. CVDN's planner path covers at most 5 edges and often stops short of the
// goal room, so an agent taught on it learns to stop short too. VLN tasks are left alone.
// Throws emnav::Error naming the task when its scan has no graph.
void useGoalRoomPaths(std::vector<Task>& tasks, const std::map<std::string, std::shared_ptr<const NavGraph>>& graphs);

// A task file: R2R (entries have "path_id") or NDH (entries have "inst_idx").
struct TaskFile {
  std::string file;
  TaskKind kind = TaskKind::kVLN;
  std::vector<R2REntry> r2r;
  std::vector<NdhEntry> ndh;
  std::vector<Task> tasks;
};
TaskFile loadTaskFile(const std::filesystem::path& file, NdhPath ref = NdhPath::kPlanner);

// Checks every entry against the graphs: the scan exists, every viewpoint named is a node,
// consecutive path viewpoints are adjacent (unless `check_edges` is false, e.g. for
// player paths recorded with gaps). Throws emnav::Error("FILE: entry N: field 'path':
// viewpoint 'ID' is not in the graph of scan S") and alike.
using GraphMap = std::map<std::string, std::shared_ptr<const NavGraph>>;
void validateTaskFile(const TaskFile& tf, const GraphMap& graphs, bool check_edges = true);

}  // namespace emnav::sim
