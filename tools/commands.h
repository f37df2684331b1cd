// Each subcommand lives in its own cmd_<name>.cpp and registers itself on the app here.
#pragma once

#include <CLI/CLI.hpp>

namespace emnav::tools {

// void addXCommand(CLI::App& app); one line per tools/cmd_x.cpp
void addRenderCommand(CLI::App& app);  // tools/cmd_render.cpp
void addInfoCommand(CLI::App& app);    // tools/cmd_info.cpp
void addBenchCommand(CLI::App& app);   // tools/cmd_bench.cpp: `emnav bench`, hosts the hooks below
void addEvalCommand(CLI::App& app);      // tools/cmd_eval.cpp
void addGenTasksCommand(CLI::App& app);  // tools/cmd_gen_tasks.cpp
void addRolloutCommand(CLI::App& app);   // tools/cmd_rollout.cpp
void addGenHousesCommand(CLI::App& app);  // tools/cmd_gen_houses.cpp
void addGraphCommand(CLI::App& app);     // tools/cmd_graph.cpp
// `emnav bench X` hooks, one per tools/bench_X.cpp, each adding its subcommand to `bench`.
// cmd_bench.cpp calls every one that is linked in (weak references), so adding a
// bench_X.cpp with its definition is enough; no edit of cmd_bench.cpp is needed.
void addBenchRender(CLI::App& bench);  // tools/bench_render.cpp
void addBenchHouses(CLI::App& bench);  // tools/bench_houses.cpp
void addBenchGraph(CLI::App& bench);   // tools/bench_graph.cpp
void addBenchTrain(CLI::App& bench);   // tools/bench_train.cpp

}  // namespace emnav::tools
