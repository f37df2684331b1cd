#include "agent/run_spec.h"

#include "assets/core/error.h"

#include <set>

namespace emnav::agent {

nlohmann::json toJson(const RunSpec& s) { return fieldsToJson(s); }

void validateRunSpec(const RunSpec& s, const std::string& where) {
  if (s.task_names.empty()) throw Error(where, "task_names (--task) is empty: give vln, ndh or vln,ndh");
  std::set<std::string> seen;
  for (const auto& t : s.task_names) {
    try {
      parseTask(t);
    } catch (const Error&) {
      throw Error(where, "task_names (--task): expected vln or ndh, got '" + t + "'");
    }
    if (!seen.insert(t).second) throw Error(where, "task_names (--task): '" + t + "' given twice");
  }
  try {
    parseNdhInputs(s.ndh_inputs);
  } catch (const Error& e) {
    throw Error(where, e.what());
  }
  if (s.ndh_supervision != "trusted" && s.ndh_supervision != "goal")
    throw Error(where,
                "ndh_supervision (--ndh-supervision): expected trusted or goal, got '" + s.ndh_supervision + "'");
  if (s.ndh_reward != "room" && s.ndh_reward != "location")
    throw Error(where, "ndh_reward (--ndh-reward): expected room or location, got '" + s.ndh_reward + "'");
  if (s.iterations < 0) throw Error(where, "iterations must be >= 0");
  if (s.eval_every < 0 || s.checkpoint_every < 0 || s.log_every < 0)
    throw Error(where, "eval_every, checkpoint_every and log_every must be >= 0");
  if (s.max_tokens < 0 || s.vocab_min_count < 1) throw Error(where, "max_tokens must be >= 0 and vocab_min_count >= 1");
  if (s.total_paths < 0) throw Error(where, "total_paths (--total-paths) must be >= 0");
  if (s.total_paths > 0 && !(s.vln_fraction >= 0 && s.vln_fraction <= 1))
    throw Error(where, "total_paths (--total-paths) needs vln_fraction (--vln-fraction) in [0, 1]");
  if (s.total_paths == 0 && s.vln_fraction >= 0)
    throw Error(where, "vln_fraction (--vln-fraction) needs total_paths (--total-paths) > 0");
  if (s.finetune_vision && (s.vision_model.empty() || s.view_images.empty()))
    throw Error(where, "finetune_vision (--finetune-vision) needs vision_model (--vision) and view_images (--images)");
}

RunSpec runSpecFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw Error(where, "expected a JSON object (a RunSpec)");
  RunSpec s;
  readFields(j, where, s);
  validateRunSpec(s, where);
  return s;
}

}  // namespace emnav::agent
