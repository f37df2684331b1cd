// Runs the emnav binary as a user's shell would, for the tests that drive the command line:
// exit code, stdout and stderr. The one runner of the test suite.
#pragma once

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace emnav::testkit {

struct RunResult {
  int code = -1;  // the exit status; -1 when the process did not exit (a signal)
  std::string out, err;
};

// `ENV emnav ARGS` (ARGS already shell-quoted; ENV e.g. "EMNAV_OSMESA_GL_VERSION=9.9 " or
// empty), capturing stdout and stderr through DIR/stdout.txt and DIR/stderr.txt.
inline RunResult runEmnav(const std::string& args, const std::filesystem::path& dir, const std::string& env = "") {
  std::filesystem::create_directories(dir);
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = env + "'" + EMNAV_BINARY + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int st = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// The same with the output captured in a fresh temporary folder, removed afterwards.
inline RunResult runEmnav(const std::string& args) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "emnav_cli_XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) return {};
  RunResult r = runEmnav(args, tmpl);
  std::filesystem::remove_all(tmpl);
  return r;
}

}  // namespace emnav::testkit
