#include "agent/formats/run_spec.h"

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
  checkFields(s, where);  // each field's own range and choices, from the field list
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
