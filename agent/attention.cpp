#include "agent/attention.h"

#include <cmath>

namespace emnav::agent {

DotAttentionImpl::DotAttentionImpl(int query_dim, int attention_dim)
    : query_(
          register_module("query", torch::nn::Linear(torch::nn::LinearOptions(query_dim, attention_dim).bias(false)))),
      scale_(1.0 / std::sqrt(double(attention_dim))) {}

AttentionResult DotAttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& keys,
                                          const torch::Tensor& values, const torch::Tensor& mask) {
  // The scores as a product and a sum, not bmm: LibTorch's CPU bmm (no MKL) loops over the
  // batch with a select and a small mm per row, forward and backward, 14 % of a small-preset
  // iteration for the three attentions (`emnav bench train --profile`).
  auto q = query_->forward(query).unsqueeze(1);  // [B, 1, A]
  auto scores = (keys * q).sum(2) * scale_;      // [B, N]
  if (mask.defined()) scores = scores.masked_fill(mask.logical_not(), -std::numeric_limits<float>::infinity());
  auto w = torch::softmax(scores, 1);
  auto context = torch::bmm(w.unsqueeze(1), values).squeeze(1);  // [B, Dv]
  return {context, w};
}

}  // namespace emnav::agent
