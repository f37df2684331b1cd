// Dot-product attention of the cross-modal parts (RCM): the query is projected to the
// attention size and compared with keys that the caller projected once (encoder states once
// per episode, the 36 views once per step and shared by both visual attentions).
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

struct AttentionResult {
  torch::Tensor context;  // [..., Dv] weighted sum of the values
  torch::Tensor weights;  // [..., N]
};

class DotAttentionImpl : public torch::nn::Module {
 public:
  DotAttentionImpl(int query_dim, int attention_dim);
  // query [..., Dq], keys [..., N, A] (already projected), values [..., N, Dv], mask [..., N]
  // bool (true = may be attended; undefined = all). The leading dimensions broadcast: one
  // decision is [B], the learner's whole trajectories [T, B] against per-episode keys [1, B].
  AttentionResult forward(const torch::Tensor& query, const torch::Tensor& keys, const torch::Tensor& values,
                          const torch::Tensor& mask = {});

 private:
  torch::nn::Linear query_{nullptr};
  double scale_;
};
TORCH_MODULE(DotAttention);

}  // namespace emnav::agent
