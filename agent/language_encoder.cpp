#include "agent/language_encoder.h"

#include "agent/vocabulary.h"

namespace emnav::agent {

namespace rnn = torch::nn::utils::rnn;

LanguageEncoderImpl::LanguageEncoderImpl(int vocab_size, int embedding_dim, int hidden, double dropout)
    : hidden_(hidden) {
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

EncodedText LanguageEncoderImpl::forward(const torch::Tensor& tokens, const torch::Tensor& lengths) {
  const auto L = tokens.size(1);
  auto x = dropout_->forward(embedding_->forward(tokens));
  auto packed = rnn::pack_padded_sequence(x, lengths, /*batch_first=*/true, /*enforce_sorted=*/false);
  auto [out, state] = lstm_->forward_with_packed_input(packed);
  auto [states, out_lengths] = rnn::pad_packed_sequence(out, /*batch_first=*/true, 0.0, L);
  // h_n: [layers * 2, B, H]; the last two rows are layer 2 forward and backward.
  const auto& h_n = std::get<0>(state);
  auto summary = torch::cat({h_n[h_n.size(0) - 2], h_n[h_n.size(0) - 1]}, 1);
  auto mask = torch::arange(L, tokens.options()).unsqueeze(0) < lengths.unsqueeze(1);
  return {states, mask, summary};
}

}  // namespace emnav::agent
