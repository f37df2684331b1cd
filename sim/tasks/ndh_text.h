// The text an agent reads of an NDH dialog, in one place: CVDN's separator tokens (<TAR> the
// target, <NAV> a navigator's question, <ORA> an oracle's answer) and which parts of the dialog
// history it reads (`--ndh-inputs`, the CVDN/paper ablation). The agent tokenizes and caps it
// (agent/formats/task_episodes.h); episode generation builds its vocabulary from it.
#pragma once

#include "sim/tasks/ndh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace emnav::sim {

// t0: the target object only; t0,ai: + the last oracle answer; t0,ai,qi: + the navigator's
// question before it; all: the whole dialog history (CVDN's "all").
enum class NdhInputs : std::uint8_t { kTarget, kTargetAnswer, kTargetAnswerQuestion, kAll };
NdhInputs parseNdhInputs(const std::string& name);  // "t0" | "t0,ai" | "t0,ai,qi" | "all"; throws emnav::Error
const char* ndhInputsName(NdhInputs n);
std::vector<std::string> ndhInputsNames();  // all of them, in the order above (the --ndh-inputs choices)

// The dialog turns the agent reads, in dialog order.
std::vector<DialogTurn> selectDialog(const std::vector<DialogTurn>& dialog, NdhInputs inputs);

// "<TAR> target" then the turns in the order given, each "<NAV> question" or "<ORA> answer".
std::string ndhInstructionText(const std::string& target, const std::vector<DialogTurn>& dialog);
// The text of the selected turns (selectDialog), newest first when asked.
std::string ndhReadText(const std::string& target, const std::vector<DialogTurn>& dialog, NdhInputs inputs,
                        bool newest_first);

}  // namespace emnav::sim
