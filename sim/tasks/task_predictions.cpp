#include "sim/tasks/task_predictions.h"

#include "assets/core/atomic_file.h"
#include "sim/tasks/task_json.h"

#include <unordered_set>

namespace emnav::sim {

std::vector<Prediction> parsePredictions(const nlohmann::json& doc, const std::string& file) {
  const auto& list = expectList(doc, file);
  std::vector<Prediction> out;
  out.reserve(list.size());
  std::unordered_set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EntryReader r(list[i], file, i);
    Prediction p;
    const char* key = r.has("instr_id") ? "instr_id" : "inst_idx";
    const auto& id = r.raw(key);  // "missing" names inst_idx when neither is there
    if (id.is_string())
      p.instr_id = id.get<std::string>();
    else if (id.is_number_integer())
      p.instr_id = std::to_string(id.get<long long>());
    else
      r.fail(key, "expected a string or an integer, got " + jsonTypeName(id));
    const auto& traj = r.raw("trajectory");
    if (!traj.is_array())
      r.fail("trajectory", "expected a list of [viewpoint, heading, elevation], got " + jsonTypeName(traj));
    if (traj.empty()) r.fail("trajectory", "empty (must start at the episode's start viewpoint)");
    for (std::size_t k = 0; k < traj.size(); ++k) {
      const auto& s = traj[k];
      const std::string field = "trajectory[" + std::to_string(k) + "]";
      if (!s.is_array() || s.size() != 3 || !s[0].is_string() || !s[1].is_number() || !s[2].is_number())
        r.fail(field, "expected [viewpoint (string), heading (number), elevation (number)], got " + s.dump());
      p.trajectory.push_back({s[0].get<std::string>(), s[1].get<double>(), s[2].get<double>()});
    }
    if (!ids.insert(p.instr_id).second) r.fail(key, "repeats id '" + p.instr_id + "'");
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<Prediction> readPredictions(const std::filesystem::path& file) {
  return parsePredictions(readJson(file), file.string());
}

nlohmann::json predictionsToJson(const std::vector<Prediction>& preds, TaskKind kind) {
  nlohmann::json doc = nlohmann::json::array();
  for (const auto& p : preds) {
    nlohmann::json j;
    if (kind == TaskKind::kNDH) {
      try {
        j["inst_idx"] = std::stoll(p.instr_id);
      } catch (const std::exception&) {
        j["instr_id"] = p.instr_id;
      }
    } else {
      j["instr_id"] = p.instr_id;
    }
    nlohmann::json t = nlohmann::json::array();
    for (const auto& s : p.trajectory) t.push_back({s.viewpoint, s.heading, s.elevation});
    j["trajectory"] = std::move(t);
    doc.push_back(std::move(j));
  }
  return doc;
}

void writePredictions(const std::filesystem::path& file, const std::vector<Prediction>& preds, TaskKind kind) {
  writeJsonAtomic(file, predictionsToJson(preds, kind), -1);
}

}  // namespace emnav::sim
