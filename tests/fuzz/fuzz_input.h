// What every fuzz target shares: the input as a file (emnav's readers take paths, and a path is
// what users hand them), and the contract under test: a reader either returns or throws
// emnav::Error. Any other exception escapes to libFuzzer, which reports it as a crash; so do
// sanitizer reports, hangs (-timeout) and runaway memory (-rss_limit_mb).
#pragma once

#include "assets/core/error.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>

namespace emnav::fuzz {

// A folder of this process's own (several targets run at once), removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("EMNAV_FUZZ_SCRATCH");
    std::filesystem::path d = (base ? std::filesystem::path(base) : std::filesystem::temp_directory_path()) /
                              ("emnav_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return dir;
}

// Writes `bytes` to scratch()/name and returns the path.
inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  return p;
}

// Inputs that are two files (a graph and its sidecar): split at the first kSeparator line.
constexpr std::string_view kSeparator = "\n--emnav-fuzz-next-file--\n";
inline std::pair<std::string_view, std::string_view> splitInput(std::string_view all) {
  const std::size_t at = all.find(kSeparator);
  if (at == std::string_view::npos) return {all, {}};
  return {all.substr(0, at), all.substr(at + kSeparator.size())};
}

// Runs the reader; emnav::Error is the one allowed failure, and its message is one line that
// names the file (one of scratch()'s).
template <typename Read>
void expectReadOrError(Read read) {
  try {
    read();
  } catch (const emnav::Error& e) {
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos || what.find(scratch().string()) == std::string::npos) {
      std::fprintf(stderr, "emnav::Error that is not one line naming the file: %s\n", what.c_str());
      std::abort();
    }
  }
}

}  // namespace emnav::fuzz
