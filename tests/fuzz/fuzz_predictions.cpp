// Leaderboard predictions (`emnav eval --predictions`, sim/tasks/task_predictions.h).
#include "sim/tasks/task_predictions.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("predictions.json", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] { emnav::sim::readPredictions(path); });
  return 0;
}
