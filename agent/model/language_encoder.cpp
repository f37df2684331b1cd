#include "agent/model/language_encoder.h"

#include "agent/formats/vocabulary.h"
#include "agent/model/fused_lstm.h"

namespace emnav::agent {

LanguageEncoderImpl::LanguageEncoderImpl(int vocab_size, int embedding_dim, int hidden, double dropout)
    : hidden_(hidden), dropout_p_(dropout) {
  embedding_ = register_module(
      "embedding",
      torch::nn::Embedding(torch::nn::EmbeddingOptions(vocab_size, embedding_dim).padding_idx(Vocabulary::kPad)));
  lstm_ = register_module("lstm", torch::nn::LSTM(torch::nn::LSTMOptions(embedding_dim, hidden)
                                                      .num_layers(2)
                                                      .bidirectional(true)
                                                      .batch_first(true)
                                                      .dropout(dropout)));
  dropout_ = register_module("dropout", torch::nn::Dropout(dropout));
}

torch::Tensor LanguageEncoderImpl::runLayer(const torch::Tensor& forward_input, const torch::Tensor& reversed_input,
                                            const torch::Tensor& lengths, int layer) {
  const auto& p = lstm_->named_parameters(false);
  auto both = [&](const std::string& name) {
    const std::string l = "_l" + std::to_string(layer);
    return torch::stack({p[name + l], p[name + l + "_reverse"]});
  };
  return fusedLstm(torch::stack({forward_input, reversed_input}), lengths, both("weight_ih"), both("weight_hh"),
                   both("bias_ih"), both("bias_hh"));
}

EncodedText LanguageEncoderImpl::forward(const torch::Tensor& tokens, const torch::Tensor& lengths) {
  const auto B = tokens.size(0), L = tokens.size(1);
  auto x = dropout_->forward(embedding_->forward(tokens));  // [B, L, E]
  const auto t = torch::arange(L, tokens.options()).unsqueeze(0);
  const auto mask = t < lengths.unsqueeze(1);  // [B, L]
  // Row b's tokens reversed in place (its padding stays behind them): an involution.
  const auto reversed = torch::where(mask, lengths.unsqueeze(1) - 1 - t, t.expand({B, L})).unsqueeze(2);
  const auto last = (lengths - 1).view({B, 1, 1}).expand({B, 1, hidden_});
  const auto keep = mask.unsqueeze(2).to(x.dtype());
  torch::Tensor input = x, h_forward, h_backward;
  for (int l = 0; l < 2; ++l) {
    if (l > 0 && dropout_p_ > 0) input = torch::dropout(input, dropout_p_, is_training());  // as nn::LSTM
    auto out = runLayer(input, input.gather(1, reversed.expand({B, L, input.size(2)})), lengths, l);
    auto forward = out[0], backward_rev = out[1];
    auto backward = backward_rev.gather(1, reversed.expand({B, L, hidden_}));
    // The final states: forward's at the last token, backward's after its last step (token 0).
    h_forward = forward.gather(1, last).squeeze(1);
    h_backward = backward_rev.gather(1, last).squeeze(1);
    input = torch::cat({forward, backward}, 2) * keep;
  }
  return {input, mask, torch::cat({h_forward, h_backward}, 1)};
}

}  // namespace emnav::agent
