// `emnav launch`: starts the processes of a multi-process job on this machine (issue #20), each
// an `emnav` with PyTorch's job variables set (agent/formats/job_environment.h), as torchrun does:
//   emnav launch --nprocs 2 -- train --distributed sync --out RUN ...
// On several machines, each runs its share of the ranks against rank 0's address:
//   machine A: emnav launch --nprocs 2 --world-size 4 --rank-offset 0 --master-addr A -- train ...
//   machine B: emnav launch --nprocs 2 --world-size 4 --rank-offset 2 --master-addr A -- train ...
// A process that fails ends the job (the synchronous mode cannot go on without a peer): the
// launcher stops the others (SIGTERM, then SIGKILL after 10 s) and exits with its status. With
// --max-restarts N (for `--distributed async`, whose learner trains on without an actor), a
// failed process of rank >= 1 is started again instead, up to N times in all; it rejoins its
// queue. After rank 0 has finished well, the others get 30 s to end before they are stopped.
#include "assets/core/error.h"
#include "tools/child_processes.h"
#include "tools/commands.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace emnav::tools {
namespace {

struct LaunchOptions {
  int nprocs = 2;
  int world_size = 0;  // 0: nprocs
  int rank_offset = 0;
  std::string master_addr = "127.0.0.1";
  int master_port = 0;  // 0: a free port (one machine only)
  int max_restarts = 0;
  std::vector<std::string> command;
};

// SIGTERM to each process, then SIGKILL to those still running after 10 s.
void stopAll(const std::map<pid_t, int>& ranks) {
  for (const auto& [p, r] : ranks) ::kill(p, SIGTERM);
  std::thread([pids = ranks] {
    std::this_thread::sleep_for(std::chrono::seconds(10));
    for (const auto& [p, r] : pids) ::kill(p, SIGKILL);
  }).detach();
}

void runLaunch(const LaunchOptions& o) {
  const int world = o.world_size > 0 ? o.world_size : o.nprocs;
  if (o.rank_offset < 0 || o.rank_offset + o.nprocs > world)
    throw CLI::ValidationError("--rank-offset", "ranks " + std::to_string(o.rank_offset) + ".." +
                                                    std::to_string(o.rank_offset + o.nprocs - 1) +
                                                    " do not fit --world-size " + std::to_string(world));
  if (o.command.empty()) throw CLI::ValidationError("COMMAND", "give the emnav command after --, e.g. -- train ...");
  if (world > o.nprocs && o.master_port == 0)
    throw CLI::ValidationError("--master-port", "required when the job spans machines (--world-size > --nprocs)");
  const int port = o.master_port > 0 ? o.master_port : freePort();
  std::vector<std::string> argv{"emnav"};
  argv.insert(argv.end(), o.command.begin(), o.command.end());
  // Children die with the launcher's group on Ctrl-C; a failure is handled below.
  std::map<pid_t, int> ranks;
  auto startRank = [&](int rank) {
    ranks[startEmnav(argv, jobVariables(rank, rank - o.rank_offset, world, port, o.master_addr))] = rank;
  };
  for (int i = 0; i < o.nprocs; ++i) startRank(o.rank_offset + i);
  int failed = 0, restarts = 0;
  bool rank0_ended = false;  // a restarted actor would wait for a learner that has finished
  // After rank 0 has finished well, the others have kGrace to end: an actor started again just
  // before it finished, and slow to start, would otherwise wait --job-timeout for it.
  constexpr auto kGrace = std::chrono::seconds(30);
  std::optional<std::chrono::steady_clock::time_point> rank0_done;
  bool stopping = false;  // the rest were stopped after rank 0's end: their status is not a failure
  while (!ranks.empty()) {
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, rank0_done ? WNOHANG : 0);
    if (pid < 0) break;
    if (pid == 0) {
      if (!stopping && std::chrono::steady_clock::now() - *rank0_done > kGrace) {
        stopping = true;
        std::fprintf(stderr,
                     "emnav launch: rank 0 has finished; stopping the %zu process(es) still running after %lld s\n",
                     ranks.size(), static_cast<long long>(kGrace.count()));
        stopAll(ranks);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto it = ranks.find(pid);
    if (it == ranks.end()) continue;
    const int rank = it->second, code = exitStatusOf(st);
    ranks.erase(it);
    rank0_ended = rank0_ended || rank == 0;
    if (rank == 0 && code == 0) rank0_done = std::chrono::steady_clock::now();
    if (code == 0 || failed || stopping) continue;
    if (rank != 0 && restarts < o.max_restarts && !rank0_ended) {
      ++restarts;
      std::fprintf(stderr, "emnav launch: rank %d exited with status %d; starting it again (restart %d of %d)\n", rank,
                   code, restarts, o.max_restarts);
      startRank(rank);
      continue;
    }
    failed = code;
    std::fprintf(stderr, "emnav launch: rank %d exited with status %d; stopping the other %zu process(es)\n", rank,
                 code, ranks.size());
    stopAll(ranks);
  }
  if (failed) std::exit(failed);
}

}  // namespace

void addLaunchCommand(CLI::App& app) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "launch",
      "Start the processes of a multi-process training job on this machine, with MASTER_ADDR, MASTER_PORT, RANK and "
      "WORLD_SIZE set (e.g. emnav launch --nprocs 2 -- train --distributed sync --out RUN ...)");
  cmd->add_option("--nprocs", o->nprocs, "processes on this machine")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--world-size", o->world_size, "processes of the whole job, on every machine (default: --nprocs)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--rank-offset", o->rank_offset, "rank of this machine's first process (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--master-addr", o->master_addr, "address of rank 0's machine")->capture_default_str();
  cmd->add_option("--master-port", o->master_port, "rank 0's port (default: a free one; required across machines)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--max-restarts", o->max_restarts,
                  "start a failed process of rank >= 1 again, up to N times in all (for --distributed async, "
                  "whose learner trains on without an actor); 0: a failure ends the job")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("command", o->command, "the emnav command every process runs, after --")->expected(-1);
  cmd->callback([o] { runLaunch(*o); });
}

}  // namespace emnav::tools
