// Generates VLN (R2R format) and NDH (CVDN format) tasks on a set of houses, per split:
//   train       paths/dialogs in the train houses
//   val_seen    new paths/dialogs in the train houses (no start-goal pair of train reused)
//   val_unseen  the val_unseen houses
//   test        the test houses (full paths kept: the data is ours)
// VLN paths are shortest paths of 4-6 edges and 5-20 m (R2R), each with three instructions
// of different styles; NDH dialogs as dialog_generator.h. Every named landmark is recorded
// in the entries' extra field "landmarks" (per instruction / per answer: object id,
// category, colour, viewpoint it is visible from), which other readers ignore.
// Vocabularies: tokens seen >= 5 times in the training text of each task; joint = union.
#pragma once

#include "sim/episodes/dialog_generator.h"
#include "sim/episodes/task_house.h"
#include "sim/tasks/ndh.h"
#include "sim/tasks/r2r.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::sim {

struct TaskGenConfig {
  int vln_per_house = 20;           // paths per train / val_unseen / test house
  int ndh_per_house = 4;            // dialogs per house
  double val_seen_fraction = 0.25;  // val_seen paths per train house = ceil(fraction * per_house)
  std::uint64_t seed = 1;
  int min_edges = 4, max_edges = 6;
  float min_length = 5.0f, max_length = 20.0f;
  int min_vocab_count = 5;
  DialogConfig dialog;
  nlohmann::json toJson() const;
};

struct SplitTasks {
  std::vector<R2REntry> r2r;
  std::vector<NdhEntry> ndh;
  int dialogs = 0;
};

struct GeneratedTasks {
  std::map<std::string, SplitTasks> splits;  // train, val_seen, val_unseen, test
  std::vector<std::string> vocab_vln, vocab_ndh, vocab_joint;
  nlohmann::json stats;
};

GeneratedTasks generateTasks(const std::vector<TaskHouse>& houses, const TaskGenConfig& cfg);

// OUT/R2R_<split>.json, OUT/NDH_<split>.json, OUT/vocab_{vln,ndh,joint}.txt, OUT/stats.json.
void writeGeneratedTasks(const GeneratedTasks& t, const std::filesystem::path& out);

// Statistics of a split (also used on real data): paths, instructions, words, lengths.
nlohmann::json splitStats(const SplitTasks& s, const std::map<std::string, NavGraphPtr>& graphs);

}  // namespace emnav::sim
