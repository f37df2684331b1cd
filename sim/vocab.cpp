#include "sim/vocab.h"

#include "assets/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace emnav::sim {

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(word), word.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '<') {  // <TAR>, <NAV>, <ORA> as single tokens
      const std::size_t end = text.find('>', i);
      if (end != std::string::npos && end - i <= 5) {
        flush();
        out.push_back(text.substr(i, end - i + 1));
        i = end;
        continue;
      }
    }
    if (std::isalnum(c) || c == '_' || c >= 0x80) {
      word += char(std::tolower(c));
    } else {
      flush();
      if (!std::isspace(c)) out.push_back(std::string(1, char(c)));
    }
  }
  flush();
  return out;
}

int countWords(const std::string& text) {
  int n = 0;
  for (const auto& t : tokenize(text)) n += std::isalnum(static_cast<unsigned char>(t[0])) ? 1 : 0;
  return n;
}

const std::vector<std::string>& Vocab::specials() {
  static const std::vector<std::string> s = {"<PAD>", "<UNK>", "<EOS>", "<BOS>"};
  return s;
}

void Vocab::add(const std::string& text) {
  for (const auto& t : tokenize(text)) ++counts_[t];
}

std::vector<std::string> Vocab::words(int min_count) const {
  std::vector<std::pair<int, std::string>> kept;
  for (const auto& [w, n] : counts_)
    if (n >= min_count) kept.push_back({-n, w});
  std::sort(kept.begin(), kept.end());
  std::vector<std::string> out = specials();
  for (const auto& [n, w] : kept) out.push_back(w);
  return out;
}

std::vector<std::string> unionVocab(const std::vector<std::vector<std::string>>& vocabs) {
  std::vector<std::string> out = Vocab::specials();
  std::set<std::string> seen(out.begin(), out.end());
  for (const auto& v : vocabs)
    for (const auto& w : v)
      if (seen.insert(w).second) out.push_back(w);
  return out;
}

void writeVocab(const std::filesystem::path& file, const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += w + "\n";
  writeFileAtomic(file, s);
}

std::vector<std::string> readVocab(const std::filesystem::path& file) {
  std::istringstream ss(readFile(file));
  std::vector<std::string> out;
  for (std::string line; std::getline(ss, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

}  // namespace emnav::sim
