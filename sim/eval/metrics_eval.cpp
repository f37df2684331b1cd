#include "sim/eval/metrics_eval.h"

#include "assets/core/error.h"
#include "sim/nav/nav_graph.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

namespace emnav::sim {

EvalReport evaluatePredictions(const std::vector<Task>& tasks, const GraphMap& graphs,
                               const std::vector<Prediction>& preds, const std::string& pred_file,
                               const MetricsConfig& cfg, bool allow_missing) {
  std::unordered_map<std::string, std::size_t> task_of;
  for (std::size_t i = 0; i < tasks.size(); ++i) task_of.emplace(tasks[i].id, i);
  std::vector<int> pred_of(tasks.size(), -1);
  for (std::size_t i = 0; i < preds.size(); ++i) {
    auto it = task_of.find(preds[i].instr_id);
    if (it == task_of.end())
      throw Error(pred_file + ": entry " + std::to_string(i) + ": field 'instr_id': no episode '" + preds[i].instr_id +
                  "' in the tasks");
    pred_of[it->second] = int(i);
  }
  EvalReport rep;
  if (!tasks.empty()) rep.kind = tasks.front().kind;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const Task& task = tasks[t];
    if (pred_of[t] < 0) {
      if (!allow_missing)
        throw Error(pred_file + ": no prediction for episode '" + task.id + "' (" +
                    std::to_string(std::count(pred_of.begin(), pred_of.end(), -1)) + " episodes missing)");
      ++rep.missing;
      continue;
    }
    const Prediction& p = preds[std::size_t(pred_of[t])];
    const std::string where = pred_file + ": entry " + std::to_string(pred_of[t]) + " ('" + p.instr_id + "')";
    auto git = graphs.find(task.scan);
    if (git == graphs.end()) throw Error(where + ": no graph for scan '" + task.scan + "'");
    const NavGraph& g = *git->second;
    std::vector<int> traj, ref, region;
    for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
      const int v = g.find(p.trajectory[k].viewpoint);
      if (v < 0)
        throw Error(where + ": field 'trajectory[" + std::to_string(k) + "]': viewpoint '" + p.trajectory[k].viewpoint +
                    "' is not in the graph of scan " + task.scan);
      traj.push_back(v);
    }
    for (const auto& id : task.path) ref.push_back(g.index(id));
    if (task.kind == TaskKind::kNDH)
      for (const auto& id : task.goal_region) region.push_back(g.index(id));
    if (traj.front() != ref.front())
      throw Error(where + ": field 'trajectory[0]': starts at '" + p.trajectory.front().viewpoint +
                  "', not at the episode's start '" + task.start + "'");
    for (std::size_t k = 1; k < traj.size(); ++k)
      if (g.distance(traj[0], traj[k]) == kUnreachable)
        throw Error(where + ": field 'trajectory[" + std::to_string(k) + "]': viewpoint '" + p.trajectory[k].viewpoint +
                    "' cannot be reached from the start");
    EpisodeScore s = scoreEpisode(g, traj, ref, region, cfg);
    s.id = task.id;
    rep.episodes.push_back(std::move(s));
  }
  rep.mean = summarize(rep.episodes);
  return rep;
}

nlohmann::json reportToJson(const EvalReport& r, bool per_episode) {
  const auto& m = r.mean;
  nlohmann::json j = {{"task", taskKindName(r.kind)},
                      {"episodes", m.episodes},
                      {"pl", m.pl},
                      {"ne", m.ne},
                      {"oracle_error", m.oracle_error},
                      {"sr", m.sr},
                      {"osr", m.osr},
                      {"spl", m.spl},
                      {"cls", m.cls},
                      {"ndtw", m.ndtw},
                      {"sdtw", m.sdtw},
                      {"steps", m.steps}};
  if (r.kind == TaskKind::kNDH) j["progress"] = m.progress;
  if (r.missing) j["missing"] = r.missing;
  if (per_episode) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : r.episodes) {
      nlohmann::json e = {{"instr_id", s.id},
                          {"scan", s.scan},
                          {"steps", s.steps},
                          {"pl", s.pl},
                          {"ne", s.ne},
                          {"oracle_error", s.oracle_error},
                          {"shortest", s.shortest},
                          {"sr", s.sr},
                          {"osr", s.osr},
                          {"spl", s.spl},
                          {"cls", s.cls},
                          {"ndtw", s.ndtw},
                          {"sdtw", s.sdtw}};
      if (s.ndh) e["progress"] = s.progress;
      list.push_back(std::move(e));
    }
    j["per_episode"] = std::move(list);
  }
  return j;
}

std::string formatTable(const std::vector<std::pair<std::string, EvalReport>>& rows) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-22s %6s %6s %6s %6s %6s %6s %6s %6s %6s %8s\n", "run", "n", "PL", "NE", "SR", "OSR",
                "SPL", "CLS", "nDTW", "SDTW", "progress");
  out += buf;
  for (const auto& [name, r] : rows) {
    const auto& m = r.mean;
    char prog[32] = "-";
    if (r.kind == TaskKind::kNDH) std::snprintf(prog, sizeof prog, "%.2f", m.progress);
    std::snprintf(buf, sizeof buf, "%-22s %6d %6.2f %6.2f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %8s\n", name.c_str(),
                  m.episodes, m.pl, m.ne, m.sr, m.osr, m.spl, m.cls, m.ndtw, m.sdtw, prog);
    out += buf;
  }
  return out;
}

std::string formatMarkdownTable(const std::vector<std::string>& labels,
                                const std::vector<std::pair<std::vector<std::string>, EvalReport>>& rows) {
  static const char* const kColumns[] = {"n", "PL", "NE", "SR", "OSR", "SPL", "CLS", "nDTW", "SDTW", "progress"};
  std::string out = "|", rule = "|";
  for (const auto& l : labels) out += " " + l + " |", rule += " --- |";
  for (const char* c : kColumns) out += std::string(" ") + c + " |", rule += " ---: |";
  out += "\n" + rule + "\n";
  char buf[256];
  for (const auto& [names, r] : rows) {
    out += "|";
    for (std::size_t i = 0; i < labels.size(); ++i) out += " " + (i < names.size() ? names[i] : "") + " |";
    const auto& m = r.mean;
    char prog[32] = "-";
    if (r.kind == TaskKind::kNDH) std::snprintf(prog, sizeof prog, "%.2f", m.progress);
    std::snprintf(buf, sizeof buf, " %d | %.2f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %s |\n", m.episodes,
                  m.pl, m.ne, m.sr, m.osr, m.spl, m.cls, m.ndtw, m.sdtw, prog);
    out += buf;
  }
  return out;
}

}  // namespace emnav::sim
