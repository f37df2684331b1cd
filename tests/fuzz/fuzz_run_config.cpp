// A training run's own files that `emnav train --resume` and `emnav evaluate` read back:
// RUN/config.json (agent/formats/run_spec.h, also `emnav train --config`) and RUN/vocab.json
// (agent/formats/vocabulary.h). The input is both, split at fuzz_input.h's separator.
#include "agent/formats/run_spec.h"
#include "agent/formats/vocabulary.h"
#include "assets/core/atomic_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [config, vocab] = emnav::fuzz::splitInput({reinterpret_cast<const char*>(data), size});
  const auto config_path = emnav::fuzz::writeInput("config.json", config);
  emnav::fuzz::expectReadOrError(
      [&] { emnav::agent::runSpecFromJson(emnav::readJson(config_path), config_path.string()); });
  const auto vocab_path = emnav::fuzz::writeInput("vocab.json", vocab);
  emnav::fuzz::expectReadOrError([&] {
    const auto v = emnav::agent::Vocabulary::fromJson(emnav::readJson(vocab_path), vocab_path.string());
    v.encode({"walk", "past", "the", "table", "<unk>", ""});
  });
  return 0;
}
