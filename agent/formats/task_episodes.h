// From sim::Tasks to the agent's Episodes for a training run: which part of an NDH dialog the
// agent reads (`--ndh-inputs`, the CVDN/paper ablation), the run's vocabulary (union over the
// tasks of the tokens seen min_count times in each task's training text) and the fixed-size
// VLN/NDH mixture (`--vln-fraction F --total-paths N`). Plain header (no torch).
#pragma once

#include "agent/formats/env_interface.h"
#include "agent/formats/vocabulary.h"
#include "sim/tasks/ndh_text.h"
#include "sim/tasks/task.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace emnav::agent {

// How a task becomes the agent's text (a run's RunSpec fixes it once).
struct TextOptions {
  sim::NdhInputs ndh_inputs = sim::NdhInputs::kAll;
  int max_tokens = 0;         // 0 = no cap
  bool newest_first = false;  // NDH: the selected turns in reverse order
};

// Tokens of what the agent reads: VLN the instruction (first max_tokens), NDH
// sim::ndhReadText; when longer than max_tokens the target part
// ("<TAR> target") is kept and the oldest dialog tokens are dropped (the latest turns matter
// most). newest_first puts the latest answer right after the target whatever the dialog's
// length (the newest tokens are then the first ones, and a cap drops the oldest from the end).
std::vector<std::string> taskTokens(const sim::Task& task, const TextOptions& text);

// Union over tasks (VLN, NDH) of the tokens seen at least min_count times in that task's
// texts; VLN's words first, then NDH's new ones, each in Vocabulary::build order.
Vocabulary buildRunVocabulary(const std::vector<std::vector<std::string>>& vln_texts,
                              const std::vector<std::vector<std::string>>& ndh_texts, int min_count);

// Which training episodes the fixed-size mixture uses: round(fraction * total) VLN and the
// rest NDH, each drawn without replacement (seeded shuffle, then the first ones, kept in
// file order). Throws emnav::Error when a pool has fewer episodes than asked.
struct MixtureCounts {
  int vln = 0, ndh = 0;
};
MixtureCounts mixtureCounts(double vln_fraction, int total);
std::vector<std::size_t> sampleWithoutReplacement(std::size_t available, int count, std::uint64_t seed,
                                                  const std::string& what);

// One Episode per task: key = key_offset + index, house = house_ids[scan] or `unknown_house`
// when the scan is not listed and unknown_house >= 0 (unseen houses at evaluation; the label
// only matters for the training loss). Throws emnav::Error for an unknown scan otherwise.
std::vector<Episode> makeEpisodes(const std::vector<sim::Task>& tasks, std::int64_t key_offset, const Vocabulary& vocab,
                                  const std::map<std::string, int>& house_ids, const TextOptions& text,
                                  int unknown_house = -1);

}  // namespace emnav::agent
