// CVDN / NDH dialog files (`NDH_<split>.json`, sim/tasks/ndh.h).
#include "sim/tasks/ndh.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("NDH_fuzz.json", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] { emnav::sim::readNdh(path); });
  return 0;
}
