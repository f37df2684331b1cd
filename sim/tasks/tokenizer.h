// Text to tokens, as the R2R / CVDN code splits it: lower-cased words, punctuation marks as
// tokens of their own, spaces dropped, CVDN's separators (<TAR>, <NAV>, <ORA>) kept whole.
// One implementation with two named rule sets, because the episode statistics and the
// agent's vocabulary were built with slightly different rules and each must stay as it was
// (a change would change every generated vocabulary or every trained run's token ids):
//   kEpisodeTokens  sim's task statistics and vocabularies (sim/tasks/vocab.h): '_' joins a
//                   word, a separator is any '<' ... '>' of at most 4 characters inside;
//   kAgentTokens    the agent's language encoder (agent/formats/vocabulary.h): an apostrophe joins a
//                   word ("don't" is one token), a separator is '<' 1-7 letters '>'.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace emnav::sim {

struct TokenRules {
  char joiner = '_';                    // a non-alphanumeric character that belongs to words
  std::size_t max_separator = 4;        // characters between '<' and '>' at most
  bool separator_letters_only = false;  // and then only letters, at least one
};

inline constexpr TokenRules kEpisodeTokens{'_', 4, false};
inline constexpr TokenRules kAgentTokens{'\'', 7, true};

std::vector<std::string> tokenize(std::string_view text, const TokenRules& rules);

}  // namespace emnav::sim
