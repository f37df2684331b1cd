#include "agent/model/attention.h"

#include "agent/model/batched_matmul.h"

#include <cmath>
#include <limits>

namespace emnav::agent {

DotAttentionImpl::DotAttentionImpl(int query_dim, int attention_dim)
    : query_(
          register_module("query", torch::nn::Linear(torch::nn::LinearOptions(query_dim, attention_dim).bias(false)))),
      scale_(1.0 / std::sqrt(double(attention_dim))) {}

AttentionResult DotAttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& keys,
                                          const torch::Tensor& values, const torch::Tensor& mask) {
  auto q = query_->forward(query);  // [..., A]
  const auto mask_scores = [&](torch::Tensor scores) {
    if (mask.defined()) scores = scores.masked_fill(mask.logical_not(), -std::numeric_limits<float>::infinity());
    return torch::softmax(scores, -1);
  };
  if (keys.dim() == 4 && keys.size(0) == 1 && q.dim() == 3) {
    // Many queries [T, B] against each episode's keys [1, B, N]: per episode a [T x A] * [A x N]
    // product, where the broadcast product below would build a [T, B, N, A] temporary (and its
    // backward two more). The transposes are read in place (batched_matmul.h).
    auto scores = batchedMatmul(q.transpose(0, 1), keys[0].transpose(1, 2)).transpose(0, 1) * scale_;  // [T, B, N]
    auto w = mask_scores(scores);
    return {batchedMatmul(w.transpose(0, 1), values[0]).transpose(0, 1), w};
  }
  // One query per key set: [1 x A] * [A x N] and [1 x N] * [N x Dv] per row.
  const auto N = values.size(-2), Dv = values.size(-1), A = q.size(-1);
  auto lead = q.sizes().vec();
  lead.back() = N;
  auto scores = batchedMatmul(q.reshape({-1, 1, A}), keys.reshape({-1, N, A}).transpose(1, 2)).view(lead) * scale_;
  auto w = mask_scores(scores);
  lead.back() = Dv;
  auto context = batchedMatmul(w.reshape({-1, 1, N}), values.reshape({-1, N, Dv})).view(lead);  // [..., Dv]
  return {context, w};
}

}  // namespace emnav::agent
