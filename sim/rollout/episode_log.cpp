#include "sim/rollout/episode_log.h"

namespace emnav::sim {

namespace {
nlohmann::json vec(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

nlohmann::json episodeToJson(const Task& task, const EpisodeLog& log) {
  nlohmann::json j;
  j["id"] = task.id;
  j["task"] = taskKindName(task.kind);
  j["scan"] = task.scan;
  j["policy"] = log.policy;
  j["instruction"] = task.instruction;
  if (task.kind == TaskKind::kNDH) {
    j["target"] = task.target;
    nlohmann::json d = nlohmann::json::array();
    for (const auto& t : task.dialog) d.push_back({{"nav_idx", t.nav_idx}, {"role", t.role}, {"message", t.message}});
    j["dialog"] = std::move(d);
  }
  j["start"] = task.start;
  j["start_heading"] = task.heading;
  j["reference_path"] = task.path;
  j["goal_region"] = task.goal_region;
  j["continuous"] = log.continuous;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : log.steps) {
    nlohmann::json e = {{"step", s.step},           {"viewpoint", s.viewpoint},    {"heading", s.heading},
                        {"elevation", s.elevation}, {"position", vec(s.position)}, {"action", s.action},
                        {"chosen", s.chosen}};
    if (!s.next_viewpoint.empty()) e["next_viewpoint"] = s.next_viewpoint;
    nlohmann::json c = nlohmann::json::array();
    for (const auto& k : s.candidates)
      c.push_back({{"viewpoint", k.viewpoint},
                   {"rel_heading", k.rel_heading},
                   {"rel_elevation", k.rel_elevation},
                   {"distance", k.distance}});
    e["candidates"] = std::move(c);
    if (!s.probabilities.empty()) e["probabilities"] = s.probabilities;
    if (log.continuous) {
      e["collided"] = s.collided;
      e["blocked"] = s.blocked;
      nlohmann::json sw = nlohmann::json::array();
      for (const auto& p : s.swept) sw.push_back(vec(p));
      e["swept"] = std::move(sw);
    }
    e["image"] = s.image;
    e["panorama"] = s.panorama;
    if (!s.depth.empty()) e["depth"] = s.depth;
    if (!s.semantic.empty()) e["semantic"] = s.semantic;
    steps.push_back(std::move(e));
  }
  j["steps"] = std::move(steps);
  j["metrics"] = log.metrics;
  return j;
}

}  // namespace emnav::sim
