// `emnav bench`: the parent of the benchmark subcommands. Each lives in tools/bench_X.cpp and
// defines addBenchX(CLI::App& bench) (declared in commands.h); the hooks are referenced
// weakly here so that a bench_X.cpp that is not written yet simply adds nothing.
#include "tools/commands.h"

namespace emnav::tools {

void addBenchHouses(CLI::App& bench) __attribute__((weak));
void addBenchGraph(CLI::App& bench) __attribute__((weak));
void addBenchTrain(CLI::App& bench) __attribute__((weak));

void addBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: throughput of rendering, house generation, graphs, training");
  bench->require_subcommand(1);
  addBenchRender(*bench);
  for (auto hook : {&addBenchHouses, &addBenchGraph, &addBenchTrain})
    if (hook) hook(*bench);
}

}  // namespace emnav::tools
