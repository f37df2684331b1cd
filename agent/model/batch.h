// Plain observations and episodes -> padded tensors, shared by the actor (one step at a time)
// and the learner (whole trajectories).
#pragma once

#include "agent/formats/env_interface.h"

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
  // Only with `with_images` (--finetune-vision): each distinct viewpoint's images once (the
  // CNN then runs on them once per step, however many samples or candidates use them).
  torch::Tensor images;           // [U, 36, H, W, 3] uint8
  torch::Tensor image_rows;       // [B] int64: row of `images` per sample; U for a finished one
  torch::Tensor candidate_views;  // [B, K] int64: the view each candidate's feature is from; -1 = padding
};
// nullptr entries (finished episodes) become zeros with only "stop" allowed, so every row of
// the softmax stays finite. Throws std::invalid_argument on inconsistent feature sizes (and,
// with_images, on observations without images or candidate views).
ObservationBatch collateObservations(const std::vector<const Observation*>& obs, int feature_dim,
                                     bool with_images = false);

}  // namespace emnav::agent
