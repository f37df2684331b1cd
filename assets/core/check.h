// Broken invariants, as opposed to bad input. A bad file or flag is an emnav::Error (error.h):
// one line naming the file, exit 1. A condition that can only fail through a bug in emnav
// (an unknown furniture kind asked of the generator, an index past a table's end) is an
// EMNAV_CHECK: it prints "emnav: internal error at FILE:LINE: CONDITION: message" and ends the
// process at once with kCheckExitCode, so a bug is never mistaken for a user's mistake and
// never caught and retried as one (pbrt's CHECK, MuJoCo's mjERROR).
#pragma once

#include <string>

namespace emnav {

constexpr int kCheckExitCode = 3;

[[noreturn]] void checkFailed(const char* file, int line, const char* condition, const std::string& message);

}  // namespace emnav

#define EMNAV_CHECK(condition, message)                                                \
  do {                                                                                 \
    if (!(condition)) ::emnav::checkFailed(__FILE__, __LINE__, #condition, (message)); \
  } while (false)
