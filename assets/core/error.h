// Bad input from a file or a user: the message names the file (or option), the entry and
// the problem. The CLI prints it as one line and exits 1.
#pragma once

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace emnav {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(oneLine(what)) {}
  // "FILE: problem"
  Error(const std::string& file, const std::string& problem) : std::runtime_error(oneLine(file + ": " + problem)) {}

  // Messages quote what the input said (an attribute, a token), which can hold line breaks
  // and control characters, or be megabytes long: those are escaped (\n, \xNN) and the
  // message cut at kMaxLength, so that it stays one readable line (found by fuzzing).
  static constexpr std::size_t kMaxLength = 1000;
  static std::string oneLine(const std::string& s) {
    std::string out;
    out.reserve(std::min(s.size(), kMaxLength));
    for (const char ch : s) {
      const auto c = static_cast<unsigned char>(ch);
      if (c == '\n') {
        out += "\\n";
      } else if (c < 0x20 || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", c);
        out += buf;
      } else {
        out += ch;
      }
      if (out.size() >= kMaxLength) {
        out += "...";
        break;
      }
    }
    return out;
  }
};

}  // namespace emnav
