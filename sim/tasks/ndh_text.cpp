#include "sim/tasks/ndh_text.h"

#include "assets/core/error.h"

#include <algorithm>

namespace emnav::sim {

NdhInputs parseNdhInputs(const std::string& name) {
  if (name == "t0") return NdhInputs::kTarget;
  if (name == "t0,ai") return NdhInputs::kTargetAnswer;
  if (name == "t0,ai,qi") return NdhInputs::kTargetAnswerQuestion;
  if (name == "all") return NdhInputs::kAll;
  throw Error("--ndh-inputs", "expected t0, t0,ai, t0,ai,qi or all, got '" + name + "'");
}

const char* ndhInputsName(NdhInputs n) {
  switch (n) {
    case NdhInputs::kTarget: return "t0";
    case NdhInputs::kTargetAnswer: return "t0,ai";
    case NdhInputs::kTargetAnswerQuestion: return "t0,ai,qi";
    case NdhInputs::kAll: return "all";
  }
  return "?";
}

std::vector<std::string> ndhInputsNames() {
  std::vector<std::string> out;
  for (NdhInputs n : {NdhInputs::kTarget, NdhInputs::kTargetAnswer, NdhInputs::kTargetAnswerQuestion, NdhInputs::kAll})
    out.push_back(ndhInputsName(n));
  return out;
}

std::vector<DialogTurn> selectDialog(const std::vector<DialogTurn>& dialog, NdhInputs inputs) {
  if (inputs == NdhInputs::kAll) return dialog;
  if (inputs == NdhInputs::kTarget) return {};
  // The last answer, and (t0,ai,qi) the question asked just before it.
  int a = -1;
  for (int i = int(dialog.size()) - 1; i >= 0 && a < 0; --i)
    if (dialog[i].role == "oracle") a = i;
  if (a < 0) return {};
  std::vector<DialogTurn> out;
  if (inputs == NdhInputs::kTargetAnswerQuestion)
    for (int i = a - 1; i >= 0; --i)
      if (dialog[i].role == "navigator") {
        out.push_back(dialog[i]);
        break;
      }
  out.push_back(dialog[a]);
  return out;
}

std::string ndhInstructionText(const std::string& target, const std::vector<DialogTurn>& dialog) {
  std::string s = "<TAR> " + target;
  for (const auto& d : dialog) s += (d.role == "navigator" ? " <NAV> " : " <ORA> ") + d.message;
  return s;
}

std::string ndhReadText(const std::string& target, const std::vector<DialogTurn>& dialog, NdhInputs inputs,
                        bool newest_first) {
  auto turns = selectDialog(dialog, inputs);
  if (newest_first) std::reverse(turns.begin(), turns.end());
  return ndhInstructionText(target, turns);
}

}  // namespace emnav::sim
