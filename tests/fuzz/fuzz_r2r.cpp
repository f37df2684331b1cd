// R2R episode files (`R2R_<split>.json`, sim/tasks/r2r.h).
#include "sim/tasks/r2r.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("R2R_fuzz.json", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] { emnav::sim::readR2R(path); });
  return 0;
}
