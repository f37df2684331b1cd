#include "assets/mesh_precheck.h"

#include "assets/core/error.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace emnav::assets {
namespace {

constexpr int kExecFailed = 126;  // the trial program could not be started: no verdict

// The first `n` bytes of the file.
std::string head(const std::filesystem::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), std::streamsize(n));
  s.resize(std::size_t(in.gcount()));
  return s;
}

// A PLY header is lines up to `end_header` (the format puts no limit on its length; 1 MiB is
// far beyond any real one).
void precheckPly(const std::filesystem::path& path) {
  const std::string h = head(path, 1 << 20);
  std::size_t at = 0;
  while (at < h.size()) {
    const std::size_t end = h.find('\n', at);
    std::string line = h.substr(at, end == std::string::npos ? std::string::npos : end - at);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    if (line == "end_header") return;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  throw Error(path.string(), "PLY header has no end_header line (truncated or corrupt file)");
}

// The trial program (emnav-mesh-trial, tools/mesh_trial): $EMNAV_MESH_TRIAL, else the one next
// to this executable; empty when there is none (the fuzz targets, Python).
std::string trialProgram() {
  if (const char* env = std::getenv("EMNAV_MESH_TRIAL"); env && *env && ::access(env, X_OK) == 0) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto next = exe.parent_path() / "emnav-mesh-trial";
  return ::access(next.c_str(), X_OK) == 0 ? next.string() : std::string();
}

// Runs the trial read in a child; throws when the child dies of a signal or runs too long.
// The child execs the trial program when there is one: a forked child of a process with
// other threads may only make async-signal-safe calls, and one that went on into assimp hung
// on an allocator lock another thread held at the fork (AddressSanitizer's, in
// `tools/test.sh --sanitize`). Without the program the child runs `read` itself (fine in a
// single-threaded process, such as a fuzz target).
void trialInChild(const std::filesystem::path& path, const std::function<void()>& read, double timeout_s) {
  const std::string program = trialProgram(), file = path.string();
  const pid_t pid = ::fork();
  if (pid < 0) return;  // cannot fork (resource limits): read without the net rather than fail
  if (pid == 0) {
    // The default actions: a fault kills the child, whatever handlers the parent installed
    // (a crash reporter, libFuzzer's), so that the parent sees the signal.
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
    // Silent: what assimp prints as it fails (an ai_assert's message) would break the CLI's
    // one-line error; the parent says what happened.
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, 1), ::dup2(null, 2);
    if (!program.empty()) {
      ::execl(program.c_str(), program.c_str(), file.c_str(), static_cast<char*>(nullptr));
      ::_exit(kExecFailed);
    }
    try {
      read();
    } catch (...) {}
    ::_exit(0);  // no atexit handlers, destructors or leak checks of the parent's state
  }
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::microseconds(200);
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return;  // the child is gone (reaped elsewhere): no verdict
    if (Clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      throw Error(path.string(), "assimp did not finish reading it in " + std::to_string(int(timeout_s)) +
                                     " s (a corrupt file, or one too large for this limit)");
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExecFailed && !program.empty()) return;
  if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0))
    throw Error(path.string(), "assimp crashed reading it (" +
                                   (WIFSIGNALED(status) ? std::string(::strsignal(WTERMSIG(status)))
                                                        : "exit status " + std::to_string(WEXITSTATUS(status))) +
                                   "): the file is corrupt or uses what assimp cannot read");
}

}  // namespace

void precheckMesh(const std::filesystem::path& path, const std::function<void()>& trial_read, double timeout_s) {
  const std::string start = head(path, 4);
  if (start.rfind("ply", 0) == 0) precheckPly(path);
  trialInChild(path, trial_read, timeout_s);
}

}  // namespace emnav::assets
