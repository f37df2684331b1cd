// One LSTM layer over whole padded sequences as a single autograd node, several independent
// directions at once. LibTorch's CPU lstm records about 12 operators a token forward and 15
// backward, each a node of the autograd graph, and the language encoder runs 4 of them (2
// layers, 2 directions) over up to 160 tokens in every iteration: that per-token overhead was
// the small preset's largest cost. Here a token costs one product (blas_gemm.h) and a few
// vectorised passes each way, with no graph; padding costs nothing, and the input and weight
// gradients are one product over all tokens.
#pragma once

#include <torch/torch.h>

#include <utility>
#include <vector>

namespace emnav::agent {

// x [D, B, L, I]: D independent directions, each with its own weights (a biLSTM's forward
// input and its reversed one), batch first. Row b has lengths[b] (int64 [B], within [0, L])
// real tokens first, then padding, which is never computed: inside, the rows are a packed
// sequence, longest first. w_ih [D, 4H, I], w_hh [D, 4H, H], b_ih and b_hh [D, 4H]. Zero
// initial state, LibTorch's gate order (i, f, g, o). Returns the hidden states [D, B, L, H],
// zero at padding: on the real tokens, torch::lstm's outputs on each row alone, to float
// rounding. Float tensors only; throws std::invalid_argument on other types or shapes.
// The two biases stay two inputs with gradients of their own: one sum feeding both would let
// autograd hand both parameters the same gradient buffer, which the next accumulation then
// adds into twice.
torch::Tensor fusedLstm(const torch::Tensor& x, const torch::Tensor& lengths, const torch::Tensor& w_ih,
                        const torch::Tensor& w_hh, const torch::Tensor& b_ih, const torch::Tensor& b_hh);

// One LSTM cell step as one autograd node: torch::lstm_cell's function (LibTorch's gate order)
// on x [B, I], h and c [B, H], w_ih [4H, I], w_hh [4H, H], b_ih and b_hh [4H]; returns
// {h', c'}. The trajectory encoder's recurrence cannot be run over a whole sequence (each
// step's input attends with the previous state), so it takes this instead of the ~13
// operators and graph nodes of LibTorch's cell.
std::pair<torch::Tensor, torch::Tensor> fusedLstmCell(const torch::Tensor& x, const torch::Tensor& h,
                                                      const torch::Tensor& c, const torch::Tensor& w_ih,
                                                      const torch::Tensor& w_hh, const torch::Tensor& b_ih,
                                                      const torch::Tensor& b_hh);

// fusedLstmCell over a recurrence of T steps known in advance (the learner's replay,
// RcmModelImpl::unroll), with the weights' gradients deferred. Each step's node computes only
// what the recurrence needs, the gradients of its input and previous state, and hands its gate
// gradients back to one node made before the first step. That node's backward runs once every
// step's has (it feeds them all), and gives each weight's gradient as one product over all
// T*B rows. Per step this leaves two products over the weights, not four, and one gradient
// accumulation per weight instead of T: at the paper preset's 33.6 MB input weights and 32
// rows, each product over the weights costs about as much as reading them.
// The input's trailing columns may be known for all steps ahead (`x_fixed` [T, B, I_fixed]:
// the previous actions); their part of the gates is one product before the first step.
class DeferredLstmCell {
 public:
  // w_ih [4H, I + I_fixed] (I: the columns given to step()), w_hh [4H, H], b_ih and b_hh
  // [4H]; x_fixed [T, B, I_fixed], or undefined for none. Throws std::invalid_argument on
  // other shapes or types.
  DeferredLstmCell(int64_t steps, int64_t batch, const torch::Tensor& x_fixed, const torch::Tensor& w_ih,
                   const torch::Tensor& w_hh, const torch::Tensor& b_ih, const torch::Tensor& b_hh);
  // Step t = 0, 1, ... (at most T): x [B, I], h and c [B, H]; returns {h', c'}, as
  // fusedLstmCell(cat(x, x_fixed[t]), h, c, ...) does.
  std::pair<torch::Tensor, torch::Tensor> step(const torch::Tensor& x, const torch::Tensor& h, const torch::Tensor& c);

 private:
  torch::Tensor w_ih_, w_hh_;           // detached: their gradients come from the deferred node
  torch::Tensor xs_, hs_;               // every step's x and h, written by the steps, read by that node
  std::vector<torch::Tensor> offsets_;  // step t's gate offsets (biases, x_fixed's part) [B, 4H]
  int64_t step_ = 0;
};

}  // namespace emnav::agent
