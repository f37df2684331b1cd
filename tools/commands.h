// Each subcommand lives in its own cmd_<name>.cpp and registers itself on the app here.
#pragma once

#include <CLI/CLI.hpp>

namespace emnav::tools {

// void addXCommand(CLI::App& app); one line per tools/cmd_x.cpp

}  // namespace emnav::tools
