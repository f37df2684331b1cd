#include "assets/core/check.h"

#include <cstdio>
#include <cstdlib>

namespace emnav {

void checkFailed(const char* file, int line, const char* condition, const std::string& message) {
  std::fprintf(stderr, "emnav: internal error at %s:%d: %s: %s\n", file, line, condition, message.c_str());
  std::fflush(stderr);
  // _Exit, not exit(): a broken invariant must not run destructors (which could write or
  // rename half-made outputs) nor unwind into a catch that reports it as bad input.
  std::_Exit(kCheckExitCode);
}

}  // namespace emnav
