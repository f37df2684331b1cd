#include "agent/train/training_pool.h"

#include "agent/formats/task_episodes.h"
#include "assets/core/error.h"

namespace emnav::agent {

std::vector<Episode> trainingPool(const std::vector<TrainEpisodes>& train, const RunSpec& spec) {
  std::vector<Episode> pool;
  if (spec.total_paths > 0) {
    const MixtureCounts counts = mixtureCounts(spec.vln_fraction, spec.total_paths);
    for (Task t : {Task::kVln, Task::kNdh}) {
      const int want = t == Task::kVln ? counts.vln : counts.ndh;
      const TrainEpisodes* s = nullptr;
      for (const auto& x : train)
        if (x.task == t) s = &x;
      if (!s) {
        if (want > 0)
          throw Error("--vln-fraction", "the mixture asks for " + std::to_string(want) + " " + taskName(t) +
                                            " episodes but --task does not include " + taskName(t));
        continue;
      }
      for (std::size_t i : sampleWithoutReplacement(s->episodes->size(), want, spec.train.seed * 31 + int(t), s->file))
        pool.push_back((*s->episodes)[i]);
    }
  } else {
    for (const auto& s : train) pool.insert(pool.end(), s.episodes->begin(), s.episodes->end());
  }
  if (pool.empty()) throw Error("run spec", "no training episodes selected");
  return pool;
}

nlohmann::json poolCounts(const std::vector<Episode>& pool) {
  nlohmann::json counts = {{"vln", 0}, {"ndh", 0}};
  for (const auto& e : pool) counts[taskName(e.task)] = counts[taskName(e.task)].get<int>() + 1;
  return counts;
}

}  // namespace emnav::agent
