#include "agent/run/run_baselines.h"

#include "agent/run/run_world.h"
#include "sim/eval/baseline.h"
#include "sim/nav/connectivity.h"

#include <set>

namespace fs = std::filesystem;

namespace emnav::agent {

fs::path runTaskFile(const RunSpec& spec, const std::string& task, const std::string& split) {
  return taskFilePath(spec.tasks, parseTask(task), split);
}

std::map<std::string, std::map<std::string, sim::EvalReport>> evaluateBaselines(const RunSpec& spec,
                                                                                const std::string& split,
                                                                                std::uint64_t seed) {
  std::map<std::string, std::map<std::string, sim::EvalReport>> out;
  for (const auto& task : spec.task_names) {
    const fs::path file = runTaskFile(spec, task, split);
    const sim::TaskFile tf = sim::loadTaskFile(file, sim::NdhPath::kPlanner);
    std::set<std::string> scans;
    for (const auto& t : tf.tasks) scans.insert(t.scan);
    const auto loaded = sim::loadGraphs(spec.tasks / "graphs", {scans.begin(), scans.end()});
    const sim::GraphMap graphs(loaded.begin(), loaded.end());
    sim::BaselineConfig bc;
    bc.seed = seed;
    for (auto b : {sim::Baseline::kRandom, sim::Baseline::kShortest, sim::Baseline::kReference}) {
      auto rep = sim::evaluatePredictions(tf.tasks, graphs, sim::runBaseline(b, tf.tasks, graphs, bc),
                                          std::string("baseline ") + sim::baselineName(b));
      rep.split = split;
      out[task][sim::baselineName(b)] = std::move(rep);
    }
  }
  return out;
}

}  // namespace emnav::agent
