#include "agent/formats/trajectory_replay.h"

#include "assets/core/check.h"
#include "assets/core/error.h"

#include <cmath>

namespace emnav::agent {

TrajectoryRecord recordOf(const Trajectory& t, std::uint64_t pool_index) {
  EMNAV_CHECK(t.mode != ActMode::kGreedy, "recordOf: greedy trajectories are not trained on");
  TrajectoryRecord r;
  r.pool_index = pool_index;
  r.episode_id = t.episode.id;
  r.sampled = t.mode == ActMode::kSample;
  r.stopped = t.stopped;
  for (const auto& s : t.steps) {
    r.actions.push_back(s.action);
    r.behaviour_logp.push_back(s.behaviour_logp);
    r.rewards.push_back(s.reward);
  }
  return r;
}

Trajectory replay(Environment& env, const Episode& episode, const TrajectoryRecord& record, const std::string& source) {
  const std::string at = "episode '" + record.episode_id + "'";
  if (record.episode_id != episode.id)
    throw Error(source, at + " is not the learner's episode " + std::to_string(record.pool_index) + " ('" + episode.id +
                            "'): the actor has another pool");
  Trajectory t;
  t.episode = episode;
  t.mode = record.sampled ? ActMode::kSample : ActMode::kTeacher;
  t.stopped = record.stopped;
  Observation obs = env.reset(episode);
  const std::size_t n = record.actions.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int a = record.actions[i];
    if (a < 0 || a >= obs.num_candidates || (!obs.navigable.empty() && !obs.navigable[std::size_t(a)]))
      throw Error(source, at + ": action " + std::to_string(a) + " at step " + std::to_string(i) +
                              " is not one of the observation's " + std::to_string(obs.num_candidates) + " candidates");
    StepResult r = env.step(a);
    // The same environment gives the same reward to the bit; a margin for another machine's
    // floating point.
    if (std::fabs(r.reward - record.rewards[i]) > 1e-4f * (1.0f + std::fabs(r.reward)))
      throw Error(source, at + ": step " + std::to_string(i) + " replays with reward " + std::to_string(r.reward) +
                              ", the actor saw " + std::to_string(record.rewards[i]));
    TrajectoryStep s;
    s.action = a;
    s.behaviour_logp = record.behaviour_logp[i];
    s.reward = r.reward;
    s.observation = std::move(obs);
    t.total_reward += r.reward;
    t.steps.push_back(std::move(s));
    const bool last = i + 1 == n;
    if (!last && (a == 0 || r.done))  // the last may end it, or be the step cap's
      throw Error(source, at + ": the episode ends at step " + std::to_string(i) + " of " + std::to_string(n) +
                              " in the learner's replay");
    if (!last) obs = std::move(r.observation);
  }
  if (record.stopped != (record.actions.back() == 0))
    throw Error(source, at + ": stopped does not match the last action");
  return t;
}

}  // namespace emnav::agent
