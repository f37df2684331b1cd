#include "agent/run/decoding.h"

namespace emnav::agent {

namespace {

// The greedy policy's distribution at each step, keyed by where each move leads.
std::vector<sim::ActionProbabilities> stepProbabilities(const Trajectory& t) {
  std::vector<sim::ActionProbabilities> out;
  for (const TrajectoryStep& s : t.steps) {
    const Observation& o = s.observation;
    if (s.probabilities.size() != std::size_t(o.num_candidates) ||
        o.candidate_viewpoints.size() != std::size_t(o.num_candidates))
      break;
    sim::ActionProbabilities p;
    p.stop = s.probabilities[0];
    for (std::size_t k = 1; k < s.probabilities.size(); ++k) p.moves[o.candidate_viewpoints[k]] = s.probabilities[k];
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

Decoded decode(Trainer& trainer, RunWorld& w, const Slice& s, const std::string& label, bool with_probabilities) {
  Decoded d;
  if (s.episodes.empty()) {
    d.report.split = s.split;
    d.report.kind = kindOf(s.task);
    return d;
  }
  w.recorder->enabled = true;
  w.recorder->paths.clear();
  const std::vector<Trajectory> trajectories = trainer.rollout(s.episodes, ActMode::kGreedy);
  w.recorder->enabled = false;
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    d.predictions.push_back({s.tasks[i].id, w.recorder->paths.at(s.offset + std::int64_t(i))});
    if (with_probabilities) d.probabilities.push_back(stepProbabilities(trajectories.at(i)));
  }
  w.recorder->paths.clear();
  d.report = sim::evaluatePredictions(s.tasks, w.graphs, d.predictions, label);
  d.report.split = s.split;
  return d;
}

}  // namespace emnav::agent
