#include "agent/model/env_classifier.h"

#include "agent/model/grl.h"

namespace emnav::agent {

EnvClassifierImpl::EnvClassifierImpl(int input_dim, int hidden, int num_houses, EnvLoss mode, double lambda)
    : mode_(mode), lambda_(lambda) {
  fc1_ = register_module("fc1", torch::nn::Linear(input_dim, hidden));
  fc2_ = register_module("fc2", torch::nn::Linear(hidden, num_houses));
}

torch::Tensor EnvClassifierImpl::forward(const torch::Tensor& z) {
  auto x = mode_ == EnvLoss::kAgnostic ? gradientReversal(z, lambda_) : z;
  return fc2_->forward(torch::relu(fc1_->forward(x)));
}

}  // namespace emnav::agent
