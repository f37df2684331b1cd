#include "agent/attention.h"

#include <cmath>

namespace emnav::agent {

DotAttentionImpl::DotAttentionImpl(int query_dim, int attention_dim)
    : query_(
          register_module("query", torch::nn::Linear(torch::nn::LinearOptions(query_dim, attention_dim).bias(false)))),
      scale_(1.0 / std::sqrt(double(attention_dim))) {}

AttentionResult DotAttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& keys,
                                          const torch::Tensor& values, const torch::Tensor& mask) {
  auto q = query_->forward(query);  // [..., A]
  if (keys.dim() == 4 && keys.size(0) == 1 && q.dim() == 3) {
    // Many queries [T, B] against each episode's keys [1, B, N]: per episode a [T x A] * [A x N]
    // product, where the broadcast product below would build a [T, B, N, A] temporary (and its
    // backward two more).
    auto scores = torch::bmm(q.transpose(0, 1), keys[0].transpose(1, 2)).transpose(0, 1) * scale_;  // [T, B, N]
    if (mask.defined()) scores = scores.masked_fill(mask.logical_not(), -std::numeric_limits<float>::infinity());
    auto w = torch::softmax(scores, -1);
    return {torch::bmm(w.transpose(0, 1), values[0]).transpose(0, 1), w};
  }
  // One query per key set. The scores as a product and a sum, not bmm, whose CPU version (no
  // MKL) loops over the batch with a select and a small mm per row, forward and backward. The
  // context stays a bmm: as a product and a sum it builds a temporary the size of the values
  // ([B, 36, 2052] for the paper preset), which made the paper's actor 10-20 % slower.
  auto scores = (keys * q.unsqueeze(-2)).sum(-1) * scale_;  // [..., N]
  if (mask.defined()) scores = scores.masked_fill(mask.logical_not(), -std::numeric_limits<float>::infinity());
  auto w = torch::softmax(scores, -1);
  const auto N = values.size(-2), Dv = values.size(-1);
  auto lead = w.sizes().vec();
  lead.back() = Dv;
  auto context = torch::bmm(w.reshape({-1, 1, N}), values.reshape({-1, N, Dv})).view(lead);  // [..., Dv]
  return {context, w};
}

}  // namespace emnav::agent
