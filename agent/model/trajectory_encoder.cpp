#include "agent/model/trajectory_encoder.h"

#include "agent/model/fused_lstm.h"

namespace emnav::agent {

TrajectoryEncoderImpl::TrajectoryEncoderImpl(int input_dim, int hidden, double dropout) : hidden_(hidden) {
  for (int l = 0; l < kLayers; ++l)
    cells_.push_back(
        register_module("cell" + std::to_string(l), torch::nn::LSTMCell(l == 0 ? input_dim : hidden, hidden)));
  dropout_ = register_module("dropout", torch::nn::Dropout(dropout));
}

LstmState TrajectoryEncoderImpl::forward(const torch::Tensor& input, const LstmState& state) {
  LstmState next;
  torch::Tensor x = input;
  for (int l = 0; l < kLayers; ++l) {
    const auto& cell = *cells_[l];
    auto [h, c] = fusedLstmCell(x, state.h[l], state.c[l], cell.weight_ih, cell.weight_hh, cell.bias_ih, cell.bias_hh);
    next.h.push_back(h);
    next.c.push_back(c);
    x = l + 1 < kLayers ? dropout_->forward(h) : h;
  }
  return next;
}

TrajectoryEncoderImpl::Replay TrajectoryEncoderImpl::replay(int64_t steps, int64_t batch, const torch::Tensor& fixed) {
  Replay r;
  r.cells_.reserve(kLayers);
  for (int l = 0; l < kLayers; ++l) {
    const auto& cell = *cells_[l];
    r.cells_.emplace_back(steps, batch, l == 0 ? fixed : torch::Tensor(), cell.weight_ih, cell.weight_hh, cell.bias_ih,
                          cell.bias_hh);
  }
  r.dropout_ = dropout_;
  return r;
}

LstmState TrajectoryEncoderImpl::Replay::step(const torch::Tensor& input, const LstmState& state) {
  LstmState next;
  torch::Tensor x = input;
  for (int l = 0; l < kLayers; ++l) {
    auto [h, c] = cells_[std::size_t(l)].step(x, state.h[l], state.c[l]);
    next.h.push_back(h);
    next.c.push_back(c);
    x = l + 1 < kLayers ? dropout_->forward(h) : h;
  }
  return next;
}

}  // namespace emnav::agent
