// One LSTM layer over whole padded sequences as a single autograd node, several independent
// directions at once. LibTorch's CPU lstm records about 12 operators a token forward and 15
// backward, each a node of the autograd graph, and the language encoder runs 4 of them (2
// layers, 2 directions) over up to 160 tokens in every iteration: that per-token overhead was
// the small preset's largest cost. Here a token costs one product (blas_gemm.h) and a few
// vectorised passes each way, with no graph; padding costs nothing, and the input and weight
// gradients are one product over all tokens.
#pragma once

#include <torch/torch.h>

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

}  // namespace emnav::agent
