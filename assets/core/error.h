// Bad input from a file or a user: the message names the file (or option), the entry and
// the problem. The CLI prints it as one line and exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace emnav {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  // "FILE: problem"
  Error(const std::string& file, const std::string& problem) : std::runtime_error(file + ": " + problem) {}
};

}  // namespace emnav
