// Each subcommand lives in its own cmd_<name>.cpp and registers itself on the app here.
#pragma once

#include <CLI/CLI.hpp>

namespace emnav::tools {

// void addXCommand(CLI::App& app); one line per tools/cmd_x.cpp
void addEvalCommand(CLI::App& app);      // tools/cmd_eval.cpp
void addGenTasksCommand(CLI::App& app);  // tools/cmd_gen_tasks.cpp

}  // namespace emnav::tools
