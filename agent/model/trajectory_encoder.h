// Trajectory encoder: a 2-layer LSTM stepped once per decision. Its input at step t is the
// attended view feature (query h_{t-1}) and, as in RCM, the previous action's feature. The
// cells are torch::nn::LSTMCell's parameters (and names), run by fusedLstmCell.
#pragma once

#include "agent/model/fused_lstm.h"

#include <torch/torch.h>

#include <vector>

namespace emnav::agent {

struct LstmState {
  std::vector<torch::Tensor> h, c;  // one [B, H] per layer
  const torch::Tensor& top() const { return h.back(); }
};

class TrajectoryEncoderImpl : public torch::nn::Module {
 public:
  static constexpr int kLayers = 2;
  TrajectoryEncoderImpl(int input_dim, int hidden, double dropout);
  LstmState forward(const torch::Tensor& input, const LstmState& state);

  // forward() over a replay of T steps known ahead (RcmModelImpl::unroll): the t-th call of
  // step(x, state) equals forward(cat(x, fixed[t]), state), with the cells' weight gradients
  // deferred to one product over all steps (DeferredLstmCell). fixed [T, B, F]: the input's
  // trailing columns for every step (the previous actions), or undefined for none.
  class Replay {
   public:
    LstmState step(const torch::Tensor& x, const LstmState& state);

   private:
    friend class TrajectoryEncoderImpl;
    std::vector<DeferredLstmCell> cells_;
    torch::nn::Dropout dropout_{nullptr};
  };
  Replay replay(int64_t steps, int64_t batch, const torch::Tensor& fixed);
  int hidden() const { return hidden_; }

 private:
  int hidden_;
  std::vector<torch::nn::LSTMCell> cells_;
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(TrajectoryEncoder);

}  // namespace emnav::agent
