// Language encoder: word embeddings (random init) and a 2-layer bidirectional LSTM over the
// instruction or dialog history; padded positions are not encoded. Both directions of a layer
// run together as one autograd node on a packed sequence (fused_lstm.h), the backward one on
// each row's tokens reversed in place. LibTorch's own packed LSTM undid its per-token slices in
// the backward pass by zeroing and adding the whole packed gradient once per token, 40 % of a
// training iteration (`emnav bench train --profile`). The parameters are torch::nn::LSTM's,
// under its names.
#pragma once

#include <torch/torch.h>

namespace emnav::agent {

struct EncodedText {
  torch::Tensor states;   // [B, L, 2H]; zero at padded positions
  torch::Tensor mask;     // [B, L] bool, true at real tokens
  torch::Tensor summary;  // [B, 2H]: last forward state and first backward state of layer 2
};

class LanguageEncoderImpl : public torch::nn::Module {
 public:
  LanguageEncoderImpl(int vocab_size, int embedding_dim, int hidden, double dropout);
  // tokens [B, L] int64 padded with 0; lengths [B] int64, each >= 1.
  EncodedText forward(const torch::Tensor& tokens, const torch::Tensor& lengths);
  int outputDim() const { return 2 * hidden_; }

 private:
  // Both directions of one layer (fused_lstm.h), on [B, L, in] each (the backward direction's
  // rows already reversed, so both have their real tokens first): outputs [2, B, L, H], the
  // forward direction's first, zero at padding.
  torch::Tensor runLayer(const torch::Tensor& forward_input, const torch::Tensor& reversed_input,
                         const torch::Tensor& lengths, int layer);
  int hidden_;
  double dropout_p_;
  torch::nn::Embedding embedding_{nullptr};
  torch::nn::LSTM lstm_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(LanguageEncoder);

}  // namespace emnav::agent
