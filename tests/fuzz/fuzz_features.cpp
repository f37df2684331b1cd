// A view feature file (`emnav train --features`, agent/formats/feature_file.h): a JSON header and raw
// float32, memory-mapped. Every row the index names is read, so that a header promising more
// data than the file holds shows up as an out-of-bounds read.
#include "agent/formats/env_interface.h"
#include "agent/formats/feature_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("features.bin", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] {
    const auto file = emnav::agent::FeatureFile::open(path);
    volatile float sum = 0;
    const std::size_t floats = std::size_t(emnav::agent::kNumViews) * std::size_t(file->dim());
    for (const auto& [scan, viewpoint] : file->index()) {
      const float* row = file->find(scan, viewpoint);
      if (row && floats > 0) sum = sum + row[0] + row[floats - 1];
    }
  });
  return 0;
}
