// Environment classifier: a 2-layer perceptron on z_t = h_t predicting the house. Behind a
// gradient reversal layer (EnvLoss::kAgnostic) it makes the trajectory encoder forget the
// house; without it (kAware) it is the paper's environment-aware ablation.
#pragma once

#include "agent/formats/config.h"

#include <torch/torch.h>

namespace emnav::agent {

class EnvClassifierImpl : public torch::nn::Module {
 public:
  EnvClassifierImpl(int input_dim, int hidden, int num_houses, EnvLoss mode, double lambda);
  torch::Tensor forward(const torch::Tensor& z);  // [B, H] -> logits [B, houses]
  EnvLoss mode() const { return mode_; }

 private:
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
  EnvLoss mode_;
  double lambda_;
};
TORCH_MODULE(EnvClassifier);

}  // namespace emnav::agent
