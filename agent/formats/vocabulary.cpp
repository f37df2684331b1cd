#include "agent/formats/vocabulary.h"

#include "assets/core/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <map>

namespace emnav::agent {

Vocabulary::Vocabulary() : Vocabulary(std::vector<std::string>{}) {}

Vocabulary::Vocabulary(const std::vector<std::string>& tokens) {
  words_ = {"<pad>", "<unk>"};
  words_.insert(words_.end(), tokens.begin(), tokens.end());
  for (int i = 0; i < int(words_.size()); ++i)
    if (!ids_.emplace(words_[i], i).second) throw Error("vocabulary", "duplicate token '" + words_[i] + "'");
}

Vocabulary Vocabulary::build(const std::vector<std::vector<std::string>>& texts, int min_count) {
  std::map<std::string, int> counts;
  for (const auto& t : texts)
    for (const auto& w : t) ++counts[w];
  std::vector<std::pair<std::string, int>> kept;
  for (const auto& [w, n] : counts)
    if (n >= min_count && w != "<pad>" && w != "<unk>") kept.emplace_back(w, n);
  std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> words;
  for (auto& [w, n] : kept) words.push_back(w);
  return Vocabulary(words);
}

int Vocabulary::id(std::string_view token) const {
  auto it = ids_.find(std::string(token));
  return it == ids_.end() ? kUnk : it->second;
}

const std::string& Vocabulary::word(int id) const {
  if (id < 0 || id >= size()) throw Error("vocabulary", "id " + std::to_string(id) + " out of range");
  return words_[id];
}

std::vector<int> Vocabulary::encode(const std::vector<std::string>& tokens, int max_length) const {
  std::vector<int> ids;
  for (const auto& t : tokens) {
    if (max_length > 0 && int(ids.size()) >= max_length) break;
    ids.push_back(id(t));
  }
  return ids;
}

nlohmann::json Vocabulary::toJson() const { return std::vector<std::string>(words_.begin() + 2, words_.end()); }

Vocabulary Vocabulary::fromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array()) throw Error(where, "vocabulary: expected a list of tokens");
  std::vector<std::string> words;
  for (const auto& w : j) {
    if (!w.is_string()) throw Error(where, "vocabulary: every token must be a string");
    words.push_back(w.get<std::string>());
  }
  try {
    return Vocabulary(words);
  } catch (const Error& e) {
    throw Error(where, e.what());
  }
}

}  // namespace emnav::agent
