// The error contract, as the process's exit code (tools/main.cpp; docs/commands.md):
//   0  done
//   1  bad input: an emnav::Error (a file, flag or entry that is wrong, named in one line) or a
//      filesystem error (a path that cannot be read or written)
//   2  bad usage: a command line that does not parse (the CLI's own errors)
//   3  a bug in emnav: an EMNAV_CHECK (check.h, which exits at once) or any other exception
//      (std::logic_error, LibTorch's c10::Error, std::bad_alloc, a JSON library exception that
//      escaped a reader, ...). Every reader turns bad input into emnav::Error, so whatever else
//      arrives here is emnav's fault, not the user's.
#pragma once

#include "assets/core/check.h"

#include <cstdio>
#include <functional>

namespace emnav {

constexpr int kBadInputExitCode = 1;
constexpr int kUsageExitCode = 2;

// Runs `body` and returns 0, or the exit code of the exception it threw, after one line on
// `err`: "emnav: error: ..." (1) or "emnav: internal error: ... (a bug in emnav; please report
// it)" (3).
int runReportingErrors(const std::function<void()>& body, std::FILE* err = stderr);

}  // namespace emnav
