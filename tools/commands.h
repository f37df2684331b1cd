// Each subcommand lives in its own cmd_<name>.cpp and registers itself on the app here.
#pragma once

#include <CLI/CLI.hpp>

namespace emnav::tools {

// One line per tools/cmd_<name>.cpp.
void addInfoCommand(CLI::App& app);
void addImportCommand(CLI::App& app);
void addAuditCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addRelightCommand(CLI::App& app);  // tools/cmd_relight.cpp
void addGenHousesCommand(CLI::App& app);
void addGraphCommand(CLI::App& app);
void addGenTasksCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
// The agent's commands (only with EMNAV_WITH_AGENT): register them in main.cpp inside its
// #ifdef EMNAV_WITH_AGENT block.
void addFeaturesCommand(CLI::App& app);    // tools/cmd_features.cpp
void addTrainCommand(CLI::App& app);       // tools/cmd_train.cpp
void addEvaluateCommand(CLI::App& app);    // tools/cmd_evaluate.cpp
void addDemoCommand(CLI::App& app);        // tools/cmd_demo.cpp
void addExperimentCommand(CLI::App& app);  // tools/cmd_experiment.cpp
void addLaunchCommand(CLI::App& app);      // tools/cmd_launch.cpp (agent-free: it runs emnav)
void addRolloutCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);  // `emnav bench`, which hosts the hooks below
// `emnav bench X`, one per tools/bench_X.cpp, each adding its subcommand to `bench`.
void addBenchRender(CLI::App& bench);  // tools/bench_render.cpp
void addBenchHouses(CLI::App& bench);  // tools/bench_houses.cpp
void addBenchGraph(CLI::App& bench);   // tools/bench_graph.cpp
void addBenchTrain(CLI::App& bench);   // tools/bench_train.cpp
void addBenchStress(CLI::App& bench);  // tools/bench_stress.cpp

}  // namespace emnav::tools
