// Gradient reversal layer (Ganin & Lempitsky 2015): identity forward, gradient * -lambda
// backward, so the classifier above it learns to tell houses apart while the encoder below
// it learns features that make that impossible.
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

torch::Tensor gradientReversal(const torch::Tensor& x, double lambda);

}  // namespace emnav::agent
