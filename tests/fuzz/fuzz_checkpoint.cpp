// A checkpoint or vision model (`emnav train --resume`, `emnav evaluate`, `emnav features
// --vision`): emnav's check of the torch archive (agent/formats/checkpoint_file.h), which every such
// file passes before LibTorch's own reader sees it. LibTorch's loading after the check is
// covered by tests/test_agent_checkpoint_file.cpp (damaged files through the whole load).
#include "agent/formats/checkpoint_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("last.pt", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] { emnav::agent::checkTorchArchive(path, "checkpoint"); });
  return 0;
}
