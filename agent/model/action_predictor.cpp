#include "agent/model/action_predictor.h"

#include "agent/model/batched_matmul.h"
#include "assets/core/check.h"

#include <limits>

namespace emnav::agent {

ActionPredictorImpl::ActionPredictorImpl(int context_dim, int feature_dim, int attention_dim, int arrangement_dim) {
  context_proj_ = register_module("context_proj",
                                  torch::nn::Linear(torch::nn::LinearOptions(context_dim, attention_dim).bias(false)));
  candidate_proj_ = register_module(
      "candidate_proj", torch::nn::Linear(torch::nn::LinearOptions(feature_dim, attention_dim).bias(false)));
  stop_ = register_parameter("stop_embedding", torch::randn({feature_dim}) * 0.1);
  if (arrangement_dim > 0)
    arrangement_proj_ = register_module(
        "arrangement_proj", torch::nn::Linear(torch::nn::LinearOptions(arrangement_dim, attention_dim).bias(false)));
}

torch::Tensor ActionPredictorImpl::withStop(const torch::Tensor& candidates) const {
  const auto K = candidates.size(-2);
  auto onehot = torch::zeros({K, 1}, candidates.options());
  onehot.index_put_({0, 0}, 1.0);
  return candidates + onehot * stop_.view({1, -1});
}

torch::Tensor ActionPredictorImpl::forward(const torch::Tensor& context, const torch::Tensor& candidates,
                                           const torch::Tensor& mask, const torch::Tensor& arrangement) {
  auto u = candidate_proj_->forward(withStop(candidates));  // [B, K, A]
  if (arrangement_proj_) {
    EMNAV_CHECK(arrangement.defined(), "ActionPredictor: the model has candidate_context but got no arrangement");
    u = u + arrangement_proj_->forward(arrangement);
  }
  auto q = context_proj_->forward(context);  // [..., A]
  const auto K = u.size(-2), A = u.size(-1);
  auto lead = q.sizes().vec();
  lead.back() = K;
  // [K x A] * [A x 1] per row, straight into the BLAS (batched_matmul.h).
  auto logits = batchedMatmul(u.reshape({-1, K, A}), q.reshape({-1, A, 1})).view(lead);  // [..., K]
  return logits.masked_fill(mask.logical_not(), -std::numeric_limits<float>::infinity());
}

}  // namespace emnav::agent
