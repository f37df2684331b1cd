// Matterport connectivity graphs and emnav's `<scan>_graph.json` sidecar beside them
// (sim/nav/connectivity.h). The input is the connectivity file, then optionally
// fuzz_input.h's separator line and the sidecar.
#include "sim/nav/connectivity.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [graph, sidecar] = emnav::fuzz::splitInput({reinterpret_cast<const char*>(data), size});
  const auto path = emnav::fuzz::writeInput("fuzz_connectivity.json", graph);
  const auto side = emnav::fuzz::scratch() / "fuzz_graph.json";
  std::error_code ec;
  std::filesystem::remove(side, ec);
  if (!sidecar.empty()) emnav::fuzz::writeInput("fuzz_graph.json", sidecar);
  emnav::fuzz::expectReadOrError([&] {
    emnav::sim::GraphSidecar extras;
    emnav::sim::readConnectivity(path, &extras);
  });
  return 0;
}
