// Vocabularies as the R2R / CVDN code builds them: the tokens of tokenizer.h
// (kEpisodeTokens), a vocabulary of the tokens seen at least `min_count` times in the
// training text (5, as the paper), after the special tokens <PAD>, <UNK>, <EOS>, <BOS>.
#pragma once

#include "sim/tasks/tokenizer.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::sim {

int countWords(const std::string& text);  // alphanumeric tokens only

class Vocab {
 public:
  static const std::vector<std::string>& specials();
  void add(const std::string& text);  // counts the tokens of a text
  // Tokens with count >= min_count, most frequent first (ties alphabetical), after specials.
  std::vector<std::string> words(int min_count = 5) const;
  const std::map<std::string, int>& counts() const { return counts_; }

 private:
  std::map<std::string, int> counts_;
};

// Union of vocabularies, specials first, then first-seen order.
std::vector<std::string> unionVocab(const std::vector<std::vector<std::string>>& vocabs);
// One token per line (atomic).
void writeVocab(const std::filesystem::path& file, const std::vector<std::string>& words);
std::vector<std::string> readVocab(const std::filesystem::path& file);

}  // namespace emnav::sim
