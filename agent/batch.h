// Plain observations and episodes -> padded tensors, shared by the actor (one step at a time)
// and the learner (whole trajectories).
#pragma once

#include "agent/env_interface.h"

#include <torch/torch.h>

#include <vector>

namespace emnav::agent {

struct TextBatch {
  torch::Tensor tokens;   // [B, L] int64, 0-padded
  torch::Tensor lengths;  // [B] int64 (>= 1: an empty instruction becomes one <unk>)
  torch::Tensor tasks;    // [B] int64
  torch::Tensor houses;   // [B] int64
};
TextBatch collateText(const std::vector<const Episode*>& episodes);

struct ObservationBatch {
  torch::Tensor views;       // [B, 36, F]
  torch::Tensor candidates;  // [B, K, F], K = the largest candidate count
  torch::Tensor mask;        // [B, K] bool
  torch::Tensor teacher;     // [B] int64, -1 where unknown
};
// nullptr entries (finished episodes) become zeros with only "stop" allowed, so every row of
// the softmax stays finite. Throws std::invalid_argument on inconsistent feature sizes.
ObservationBatch collateObservations(const std::vector<const Observation*>& obs, int feature_dim);

}  // namespace emnav::agent
