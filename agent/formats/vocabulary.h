// Token <-> id map of the language encoder: id 0 pads, id 1 is the one out-of-vocabulary id.
// Built from the training instructions of all tasks (tokens seen at least min_count times).
#pragma once

#include "sim/tasks/tokenizer.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace emnav::agent {

class Vocabulary {
 public:
  static constexpr int kPad = 0;
  static constexpr int kUnk = 1;

  Vocabulary();  // just <pad> and <unk>
  // `tokens` are the words after <pad> and <unk>, in id order; duplicates throw emnav::Error.
  explicit Vocabulary(const std::vector<std::string>& tokens);
  // Every token of `texts` seen at least `min_count` times, sorted by count then spelling.
  static Vocabulary build(const std::vector<std::vector<std::string>>& texts, int min_count);

  int size() const { return int(words_.size()); }
  int id(std::string_view token) const;  // kUnk when absent
  const std::string& word(int id) const;
  std::vector<int> encode(const std::vector<std::string>& tokens, int max_length = 0) const;  // 0 = no cap
  const std::vector<std::string>& words() const { return words_; }

  nlohmann::json toJson() const;
  static Vocabulary fromJson(const nlohmann::json& j, const std::string& where);

 private:
  std::vector<std::string> words_;
  std::unordered_map<std::string, int> ids_;
};

// The language encoder's tokens: lower-case words and punctuation marks as separate tokens
// ("Go left." -> go, left, .), CVDN separators such as <TAR>, <NAV>, <ORA> kept whole
// (sim/tasks/tokenizer.h, the agent's rules).
inline std::vector<std::string> tokenize(std::string_view text) { return sim::tokenize(text, sim::kAgentTokens); }

}  // namespace emnav::agent
