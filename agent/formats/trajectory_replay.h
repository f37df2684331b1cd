// Between a Trajectory and its message (training_messages.h): an actor sends the actions, the
// learner replays them in its own environment to get the observations back. Torch-free.
#pragma once

#include "agent/formats/training_messages.h"
#include "agent/formats/trajectory.h"

#include <string>
#include <vector>

namespace emnav::agent {

// The record of a teacher-forced or sampled trajectory of pool[pool_index].
TrajectoryRecord recordOf(const Trajectory& t, std::uint64_t pool_index);

// Runs record.actions from env.reset(episode): the observations, with the record's actions,
// behaviour log-probabilities and rewards. Throws emnav::Error naming `source` when the
// episode is not the record's, or the replay differs from what the actor saw (an action the
// observation does not offer, another reward, an end before the last action): the actor
// trained on other data.
Trajectory replay(Environment& env, const Episode& episode, const TrajectoryRecord& record, const std::string& source);

}  // namespace emnav::agent
