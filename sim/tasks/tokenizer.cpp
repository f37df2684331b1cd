#include "sim/tasks/tokenizer.h"

#include <algorithm>
#include <cctype>

namespace emnav::sim {
namespace {

bool isSeparator(std::string_view inner, const TokenRules& rules) {
  if (inner.size() > rules.max_separator) return false;
  if (!rules.separator_letters_only) return true;
  return !inner.empty() &&
         std::all_of(inner.begin(), inner.end(), [](char c) { return std::isalpha((unsigned char)c); });
}

}  // namespace

std::vector<std::string> tokenize(std::string_view text, const TokenRules& rules) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(word), word.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '<') {
      const std::size_t close = text.find('>', i);
      if (close != std::string_view::npos && isSeparator(text.substr(i + 1, close - i - 1), rules)) {
        flush();
        out.emplace_back(text.substr(i, close - i + 1));
        i = close;
        continue;
      }
    }
    if (std::isalnum(c) || c == static_cast<unsigned char>(rules.joiner) || c >= 0x80) {
      word += char(std::tolower(c));
    } else {
      flush();
      if (!std::isspace(c)) out.emplace_back(1, char(c));
    }
  }
  flush();
  return out;
}

}  // namespace emnav::sim
