// Where each navigable direction lies among the others, from their orientations alone: how
// many other candidates are within 45 and within 90 degrees to its left and to its right.
// The action predictor scores candidates one at a time, so "take the leftmost way" or "the
// right one of the two behind you" (sim::InstructionGrammar::whichWay) depends on the other
// candidates in a way no per-candidate score of (sin, cos) can express; these 4 values give
// each candidate that context. Left/right ordering does not depend on the frame, so the
// values mean the same after "turn around".
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

// orientation [B, K, >=2] with [..., 0] = sin and [..., 1] = cos of the candidate's heading
// relative to the agent (positive = to the right); mask [B, K] bool (true = navigable).
// Candidate 0 (stop) and non-navigable candidates neither count nor get values (zeros).
// Returns [B, K, 4]: (left within 45, right within 45, left within 90, right within 90),
// each count capped at 2 and divided by 2.
torch::Tensor candidateArrangement(const torch::Tensor& orientation, const torch::Tensor& mask);

}  // namespace emnav::agent
