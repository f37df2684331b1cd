#include "sim/tasks/vocab.h"

#include "assets/core/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace emnav::sim {

int countWords(const std::string& text) {
  int n = 0;
  for (const auto& t : tokenize(text, kEpisodeTokens)) n += std::isalnum(static_cast<unsigned char>(t[0])) ? 1 : 0;
  return n;
}

const std::vector<std::string>& Vocab::specials() {
  static const std::vector<std::string> s = {"<PAD>", "<UNK>", "<EOS>", "<BOS>"};
  return s;
}

void Vocab::add(const std::string& text) {
  for (const auto& t : tokenize(text, kEpisodeTokens)) ++counts_[t];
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
