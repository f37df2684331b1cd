// Trajectory encoder: a 2-layer LSTM stepped once per decision. Its input at step t is the
// attended view feature (query h_{t-1}) and, as in RCM, the previous action's feature. The
// cells are torch::nn::LSTMCell's parameters (and names), run by fusedLstmCell.
#pragma once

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
  int hidden() const { return hidden_; }

 private:
  int hidden_;
  std::vector<torch::nn::LSTMCell> cells_;
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(TrajectoryEncoder);

}  // namespace emnav::agent
