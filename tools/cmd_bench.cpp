// `emnav bench`: the parent of the benchmark subcommands, each in tools/bench_X.cpp.
#include "tools/commands.h"

namespace emnav::tools {

void addBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks: throughput of rendering, house generation, graphs, training; a load test");
  bench->require_subcommand(1);
  addBenchRender(*bench);
  addBenchHouses(*bench);
  addBenchGraph(*bench);
  addBenchStress(*bench);
#ifdef EMNAV_WITH_AGENT
  addBenchTrain(*bench);
#endif
}

}  // namespace emnav::tools
