// Keeping model replicas in step: the actor's copy of the policy, and the data-parallel
// workers' learner replicas, whose gradients are averaged into the learner's before its step.
#pragma once

#include "agent/model.h"

#include <vector>

namespace emnav::agent {

// Copies `from`'s parameter values into `to` (same config), by name, without autograd.
void copyParameters(RcmModel& from, RcmModel& to);

// master.grad = (master.grad + sum of replicas' grads) / (1 + replicas), parameter by
// parameter (same config, so the same order). An undefined gradient (a part a replica's
// batch never reached, e.g. the other task's encoder) counts as zero.
void averageGradients(RcmModel& master, const std::vector<RcmModel*>& replicas);

}  // namespace emnav::agent
