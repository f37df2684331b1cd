// Language encoder: word embeddings (random init) and a 2-layer bidirectional LSTM over the
// instruction or dialog history; padded positions are packed away, not encoded.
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
  int hidden_;
  torch::nn::Embedding embedding_{nullptr};
  torch::nn::LSTM lstm_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(LanguageEncoder);

}  // namespace emnav::agent
