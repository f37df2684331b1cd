// Action predictor (RCM): score_d = [h_t; c_text; c_visual] W_c . (u_d W_u) over the
// candidates u_d, where candidate 0 is "stop" and carries a learned stop embedding added to
// its feature. Candidates that are not navigable get -inf, i.e. probability exactly zero.
// With `arrangement_dim` > 0 the score also sees each candidate's arrangement among the
// others: u_d W_u + r_d W_r (candidate_arrangement.h; not in the paper).
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

class ActionPredictorImpl : public torch::nn::Module {
 public:
  ActionPredictorImpl(int context_dim, int feature_dim, int attention_dim, int arrangement_dim = 0);
  // context [..., C], candidates [..., K, F], mask [..., K] bool (true = navigable),
  // arrangement [..., K, arrangement_dim] (undefined when arrangement_dim is 0). Returns masked
  // logits [..., K]; the leading dimensions are [B] for one decision, [T, B] for the learner's.
  torch::Tensor forward(const torch::Tensor& context, const torch::Tensor& candidates, const torch::Tensor& mask,
                        const torch::Tensor& arrangement = {});
  // Candidate features with the stop embedding added to candidate 0: what the chosen
  // action feeds back to the trajectory encoder.
  torch::Tensor withStop(const torch::Tensor& candidates) const;

 private:
  torch::nn::Linear context_proj_{nullptr}, candidate_proj_{nullptr}, arrangement_proj_{nullptr};
  torch::Tensor stop_;
};
TORCH_MODULE(ActionPredictor);

}  // namespace emnav::agent
