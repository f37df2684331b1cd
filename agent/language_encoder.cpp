#include "agent/language_encoder.h"

#include "agent/vocabulary.h"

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

torch::Tensor LanguageEncoderImpl::runDirection(const torch::Tensor& input, int layer, bool reverse) {
  const std::string suffix = "_l" + std::to_string(layer) + (reverse ? "_reverse" : "");
  const auto& p = lstm_->named_parameters(false);
  const std::vector<torch::Tensor> params{p["weight_ih" + suffix], p["weight_hh" + suffix], p["bias_ih" + suffix],
                                          p["bias_hh" + suffix]};
  auto zero = torch::zeros({1, input.size(0), hidden_}, input.options());
  return std::get<0>(torch::lstm(input, {zero, zero}, params, /*has_biases=*/true, /*num_layers=*/1,
                                 /*dropout=*/0.0, is_training(), /*bidirectional=*/false, /*batch_first=*/true));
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
    auto forward = runDirection(input, l, false);
    auto backward_rev = runDirection(input.gather(1, reversed.expand({B, L, input.size(2)})), l, true);
    auto backward = backward_rev.gather(1, reversed.expand({B, L, hidden_}));
    // The final states: forward's at the last token, backward's after its last step (token 0).
    h_forward = forward.gather(1, last).squeeze(1);
    h_backward = backward_rev.gather(1, last).squeeze(1);
    input = torch::cat({forward, backward}, 2) * keep;
  }
  return {input, mask, torch::cat({h_forward, h_backward}, 1)};
}

}  // namespace emnav::agent
