// Keeping model replicas in step in one process: the actor's copy of the policy, and the
// data-parallel workers' learner replicas, read the learner's parameters in place.
#pragma once

#include "agent/model/model.h"

namespace emnav::agent {

// `to`'s parameters (same config) become `from`'s, by name: the same memory, so every update
// of `from` reaches `to` without a copy (the paper preset's parameters are 64 MB). `to` keeps
// its own gradients and modes. O(parameters), no data moves; idempotent.
void shareParameters(RcmModel& from, RcmModel& to);

}  // namespace emnav::agent
