#include "assets/name_match.h"

#include <algorithm>
#include <cctype>

namespace emnav::assets {
namespace {

std::vector<std::string> words(const std::string& folded) {
  std::vector<std::string> out;
  std::string w;
  for (char c : folded + " ") {
    if (c == ' ' || c == '-') {
      if (!w.empty()) out.push_back(w), w.clear();
    } else {
      w += c;
    }
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string foldName(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const unsigned char d = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0;
    if (c == 0xC3 && d) {  // Latin-1: À..Þ -> à..þ (not ×)
      out += char(c);
      out += char(d >= 0x80 && d <= 0x9E && d != 0x97 ? d + 0x20 : d);
      ++i;
    } else if (c == 0xD0 && d >= 0x90 && d <= 0xAF) {  // Cyrillic А..Я -> а..я
      out += d < 0xA0 ? char(0xD0) : char(0xD1);
      out += char(d < 0xA0 ? d + 0x20 : d - 0x20);
      ++i;
    } else if (c == 0xD0 && d >= 0x80 && d <= 0x8F) {  // Ѐ..Џ -> ѐ..џ
      out += char(0xD1), out += char(d + 0x10);
      ++i;
    } else if (std::isalpha(c) || c >= 0x80 || c == '-') {
      out += char(std::tolower(c));
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '-')) out.pop_back();
  return out;
}

int matchName(const std::string& name, std::size_t rows, const std::vector<const char*>& (*names_of)(std::size_t)) {
  const std::string f = foldName(name);
  if (f.empty()) return -1;
  // 1. The whole name; 2. a word of it, or up to four adjacent words ("living room", "salle à
  // manger"), longest first; 3. the end of a word, the longest ending first.
  for (std::size_t r = 0; r < rows; ++r)
    for (const char* n : names_of(r))
      if (f == n) return int(r);
  const std::vector<std::string> ws = words(f);
  std::vector<std::string> grams = ws;
  for (std::size_t n = 2; n <= 4; ++n)
    for (std::size_t i = 0; i + n <= ws.size(); ++i) {
      std::string g = ws[i];
      for (std::size_t k = 1; k < n; ++k) g += " " + ws[i + k];
      grams.push_back(g);
    }
  std::stable_sort(grams.begin(), grams.end(),
                   [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& g : grams)
    for (std::size_t r = 0; r < rows; ++r)
      for (const char* n : names_of(r))
        if (g == n) return int(r);
  int best = -1;
  std::size_t best_len = 0;
  for (const std::string& w : ws)
    for (std::size_t r = 0; r < rows; ++r)
      for (const char* n : names_of(r)) {
        const std::size_t len = std::char_traits<char>::length(n);
        if (len >= 3 && len > best_len && len < w.size() && endsWith(w, n)) best = int(r), best_len = len;
      }
  return best;
}

}  // namespace emnav::assets
