// Multi-process training (issue #20; `emnav launch`, `emnav train --distributed sync|async`).
// Synchronous mode (agent/train/process_group.h): 2 processes over loopback (c10d Gloo, a TCPStore)
// train exactly as `--workers 2` in one process, and a resumed job equals an uninterrupted
// one; a process that dies ends the job with an error instead of a hang; missing job variables
// are a one-line error. Asynchronous mode (agent/distributed/async_training.h): lock-step runs have
// exactly one update of staleness, weights below 1, and repeat exactly, also when an actor is
// killed and started again; 3 processes train the
// loss down; a killed actor leaves the learner training; a restarted learner resumes and the
// actors reconnect; the launcher starts a dead actor again. Inputs: 3 generated houses, their tasks and untrained 8-d
// features (the CLI).
#include "agent/model/model.h"
#include "agent/run/run_dir.h"
#include "agent/run/training_run.h"
#include "agent/train/checkpoint.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace emnav::agent;

namespace {

fs::path root() {
  static const fs::path r = fs::temp_directory_path() / ("emnav_distributed_" + std::to_string(::getpid()));
  return r;
}

int run(const std::string& args, std::string* err = nullptr) {
  const fs::path e = root() / "stderr.txt";
  const int rc = std::system((std::string(EMNAV_BINARY) + " " + args + " > /dev/null 2> " + e.string()).c_str());
  if (err) *err = emnav::readFile(e);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The inputs and the train flags every run here shares (made once); kSchedule evaluates and
// checkpoints every 3 iterations.
const std::string kSchedule = " --eval-every 3 --checkpoint-every 3";
const std::string& inputs() {
  static const std::string flags =
      [] {
        fs::remove_all(root());
        fs::create_directories(root());
        const fs::path h = root() / "houses", t = root() / "tasks", f = root() / "features";
        if (run("gen-houses --count 3 --seed 5 --threads 2 --out " + h.string()) != 0 ||
            run("gen-tasks --vln-per-house 6 --ndh-per-house 2 --threads 2 --houses " + h.string() + " --out " +
                t.string()) != 0 ||
            run("features --epochs 0 --feature-dim 8 --width 16 --height 16 --views-per-node 1 --houses " + h.string() +
                " --graphs " + (t / "graphs").string() + " --out " + f.string()) != 0)
          throw std::runtime_error("could not make the houses, tasks and features");
        std::ofstream(root() / "tiny.json")
            << R"({"train": {"model": {"embedding_dim": 8, "encoder_hidden": 8, "decoder_hidden": 16,)"
            << R"( "attention_dim": 8, "classifier_hidden": 8}}})";
        return "--config " + (root() / "tiny.json").string() + " --houses " + h.string() + " --tasks " + t.string() +
               " --features " + (f / "features.bin").string() + " --batch-size 6 --max-steps 6 --log-every 1 --seed 4";
      }();
  return flags;
}

struct RemoveRoot : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root(), ec);
  }
};
const auto* const kRemoveRoot = ::testing::AddGlobalTestEnvironment(new RemoveRoot);

std::vector<float> parameters(const fs::path& run_dir) {
  const RunSpec spec = readRunSpec(run_dir);
  RcmModel model(spec.train.model);
  loadCheckpointParameters(run_dir / "checkpoints" / "last.pt", model);
  std::vector<float> out;
  for (const auto& p : model->parameters()) {
    auto t = p.detach().contiguous();
    out.insert(out.end(), t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
  }
  return out;
}

// The lines of a JSONL log; none while it does not exist.
std::vector<nlohmann::json> lines(const fs::path& f) {
  std::vector<nlohmann::json> out;
  std::error_code ec;
  if (!fs::exists(f, ec)) return out;
  std::istringstream is(emnav::readFile(f));
  for (std::string l; std::getline(is, l);) {
    auto j = nlohmann::json::parse(l, nullptr, false);  // a line being written is skipped
    if (!j.is_discarded()) out.push_back(std::move(j));
  }
  return out;
}

void expectSameRun(const fs::path& a, const fs::path& b) {
  const auto pa = parameters(a), pb = parameters(b);
  ASSERT_EQ(pa.size(), pb.size());
  double worst = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, double(std::fabs(pa[i] - pb[i])));
  EXPECT_LE(worst, 1e-6) << "largest parameter difference";
  const auto ta = lines(a / "train.jsonl"), tb = lines(b / "train.jsonl");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) {
    EXPECT_EQ(ta[i]["iteration"], tb[i]["iteration"]);
    for (const char* k : {"loss", "bc_loss", "pg_loss", "env_loss"})
      EXPECT_NEAR(ta[i][k].get<double>(), tb[i][k].get<double>(), 1e-5) << k << " at line " << i;
  }
  const auto ma = lines(a / "metrics.jsonl"), mb = lines(b / "metrics.jsonl");
  ASSERT_EQ(ma.size(), mb.size());
  ASSERT_FALSE(ma.empty());
  for (std::size_t i = 0; i < ma.size(); ++i) EXPECT_EQ(ma[i]["metrics"], mb[i]["metrics"]) << "metrics line " << i;
}

// Starts `emnav ARGS` with `env` added, its stderr and stdout (spdlog's warnings) to err_file;
// returns its pid.
pid_t spawn(const std::string& args, const std::map<std::string, std::string>& env, const fs::path& err_file) {
  std::vector<std::string> argv{EMNAV_BINARY};
  std::istringstream words(args);
  for (std::string a; words >> a;) argv.push_back(a);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
  std::FILE* e = std::fopen(err_file.c_str(), "w");
  if (e) ::dup2(::fileno(e), 2), ::dup2(::fileno(e), 1);
  std::vector<char*> ptrs;
  for (auto& a : argv) ptrs.push_back(a.data());
  ptrs.push_back(nullptr);
  ::execv(ptrs[0], ptrs.data());
  ::_exit(127);
}

// The exit status of `pid` within `seconds` (then it is killed: -1).
int waitExit(pid_t pid, int seconds) {
  int st = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (::waitpid(pid, &st, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(seconds)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// Polls `done` every 100 ms; false if it is still not done after `seconds`.
template <class F>
bool waitFor(F done, int seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!done()) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(seconds)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

// Waits until `f` has at least n lines (false after `seconds`).
bool waitLines(const fs::path& f, std::size_t n, int seconds) {
  return waitFor([&] { return lines(f).size() >= n; }, seconds);
}

// The launcher's child whose RANK is `rank` (0: none).
pid_t childWithRank(pid_t launcher, int rank) {
  const std::string var = "RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string stat_text, env;
    try {  // a process may end while it is read
      stat_text = emnav::readFile(e.path() / "stat");
      env = emnav::readFile(e.path() / "environ");
    } catch (const emnav::Error&) {
      continue;
    }
    std::istringstream stat(stat_text);
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid != launcher) continue;
    if (env.find('\0' + var + '\0') != std::string::npos || env.rfind(var + '\0', 0) == 0)
      return pid_t(std::stol(name));
  }
  return 0;
}

}  // namespace

TEST(Distributed, TwoProcessesTrainAsTwoWorkersInOneProcess) {
  const fs::path one = root() / "workers2", two = root() / "procs2";
  std::string err;
  ASSERT_EQ(run("train " + inputs() + kSchedule + " --iterations 6 --workers 2 --out " + one.string(), &err), 0) << err;
  ASSERT_EQ(run("launch --nprocs 2 -- train " + inputs() + kSchedule + " --iterations 6 --distributed sync --out " +
                    two.string(),
                &err),
            0)
      << err;
  EXPECT_EQ(readRunSpec(two).train.workers, 2);
  expectSameRun(one, two);
  // Only rank 0 wrote: one set of logs, no temporaries.
  for (const auto& e : fs::recursive_directory_iterator(two))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Distributed, ResumedJobEqualsUninterruptedJob) {
  const fs::path whole = root() / "whole", parts = root() / "parts";
  std::string err;
  ASSERT_EQ(run("launch --nprocs 2 -- train " + inputs() + kSchedule + " --iterations 6 --distributed sync --out " +
                    whole.string(),
                &err),
            0)
      << err;
  ASSERT_EQ(run("launch --nprocs 2 -- train " + inputs() + kSchedule + " --iterations 3 --distributed sync --out " +
                    parts.string(),
                &err),
            0)
      << err;
  // The second half resumes from iteration 3's checkpoint, whose actor RNG states came from
  // both processes.
  ASSERT_EQ(run("launch --nprocs 2 -- train --resume --iterations 6 --distributed sync --out " + parts.string(), &err),
            0)
      << err;
  expectSameRun(whole, parts);
}

TEST(Distributed, ADeadProcessEndsTheJobInsteadOfHanging) {
  const fs::path out = root() / "killed", err_file = root() / "killed.err";
  const pid_t launcher =
      spawn("launch --nprocs 2 -- train " + inputs() +
                " --iterations 100000 --eval-every 0 --checkpoint-every 0 --distributed sync --out " + out.string(),
            {}, err_file);
  ASSERT_GT(launcher, 0);
  // Wait until the job trains, then kill rank 1: the launcher's child whose RANK is 1.
  ASSERT_TRUE(waitLines(out / "train.jsonl", 3, 120)) << "the job did not start training";
  const pid_t rank1 = childWithRank(launcher, 1);
  ASSERT_GT(rank1, 0) << "no process with RANK=1 under the launcher";
  ::kill(rank1, SIGKILL);
  // The launcher must end within the collective's failure and its 10 s grace, with an error.
  const int code = waitExit(launcher, 90);
  ASSERT_NE(code, -1) << "the job hung after a process died";
  EXPECT_NE(code, 0);
  const std::string err = emnav::readFile(err_file);
  // Usually rank 1 (SIGKILL: 137) is reaped first; rank 0, whose collective failed, may be.
  EXPECT_NE(err.find("emnav launch: rank "), std::string::npos) << err;
}

TEST(Distributed, MissingJobVariablesAreOneLineErrors) {
  std::string err;
  EXPECT_EQ(run("train " + inputs() + " --iterations 1 --distributed sync --out " + (root() / "novars").string(), &err),
            1);
  EXPECT_NE(err.find("environment variable WORLD_SIZE: not set"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(root() / "novars"));
  EXPECT_EQ(run("launch --nprocs 2 -- train " + inputs() + " --iterations 1 --workers 3 --distributed sync --out " +
                    (root() / "mismatch").string(),
                &err),
            1);
  EXPECT_NE(err.find("must equal WORLD_SIZE (2)"), std::string::npos) << err;
}

// ---------------------------------------------------------------------------------------------
// The asynchronous actor-learner (agent/distributed/async_training.h): rank 0 learns, ranks 1.. act.

namespace {

// A process of a job started by hand (as a cluster scheduler would), not by the launcher.
std::map<std::string, std::string> jobVars(int rank, int world, int port) {
  return {{"MASTER_ADDR", "127.0.0.1"},
          {"MASTER_PORT", std::to_string(port)},
          {"RANK", std::to_string(rank)},
          {"WORLD_SIZE", std::to_string(world)}};
}

// A free port for a hand-started job, the kernel's pick (as `emnav launch` picks one).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  if (fd >= 0) ::close(fd);
  if (!ok) throw std::runtime_error("no free port");
  return ntohs(a.sin_port);
}

// Ranks 0..world-1 of `emnav ARGS` started by hand; rank r's stderr in root()/NAME_r.err.
struct HandJob {
  std::string name;
  int port = 0;
  std::vector<pid_t> pids;
  HandJob(const std::string& job_name, const std::string& args, int world) : name(job_name), port(freePort()) {
    for (int r = 0; r < world; ++r) pids.push_back(spawn(args, jobVars(r, world, port), err(r)));
  }
  fs::path err(int r) const { return root() / (name + "_" + std::to_string(r) + ".err"); }
  std::string errText(int r) const { return emnav::readFile(err(r)); }
  void kill(int r) {
    ::kill(pids[std::size_t(r)], SIGKILL);
    ::waitpid(pids[std::size_t(r)], nullptr, 0);
  }
};

double meanOf(const std::vector<nlohmann::json>& ls, std::size_t from, std::size_t to, const char* key) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += ls[i][key].get<double>();
  return s / double(to - from);
}

}  // namespace

TEST(Distributed, AsyncLockstepLearnsWithExactlyOneUpdateOfStalenessCorrected) {
  const fs::path a = root() / "lockstep_a", b = root() / "lockstep_b";
  for (const auto& out : {a, b}) {
    std::string err;
    ASSERT_EQ(run("launch --nprocs 3 -- train " + inputs() + kSchedule +
                      " --iterations 6 --distributed async --lockstep --out " + out.string(),
                  &err),
              0)
        << err;
  }
  EXPECT_EQ(readRunSpec(a).train.workers, 2);  // the actors
  EXPECT_TRUE(readRunSpec(a).train.learner.vtrace);
  // Deterministic: the same parameters, losses and evaluations.
  expectSameRun(a, b);
  const auto ls = lines(a / "train.jsonl");
  ASSERT_EQ(ls.size(), 6u);
  // Update 1 learns on batches of the initial parameters (no lag: the weights are 1); update j
  // on batches of update j-1's parameters.
  EXPECT_EQ(ls[0]["policy_lag"].get<double>(), 0.0);
  EXPECT_NEAR(ls[0]["mean_rho"].get<double>(), 1.0, 1e-5);
  double lowest = 1;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    EXPECT_EQ(ls[i]["policy_lag"].get<double>(), 1.0) << "update " << i + 1;
    lowest = std::min(lowest, ls[i]["mean_rho"].get<double>());
  }
  // The learner's policy differs from the actors': some importance weights fall below 1.
  EXPECT_LT(lowest, 1.0 - 1e-4);
}

// An actor killed mid-run and started again (the same rank) continues its queue, its sampler
// and its sampling where the dead one stopped: the lock-step job ends exactly as an
// uninterrupted one.
TEST(Distributed, AsyncLockstepWithARestartedActorEqualsAnUninterruptedRun) {
  const fs::path straight = root() / "lockstep_straight", restarted = root() / "lockstep_restarted";
  const std::string args =
      inputs() + " --iterations 150 --eval-every 50 --checkpoint-every 50 --distributed async " + "--lockstep --out ";
  std::string err;
  ASSERT_EQ(run("launch --nprocs 3 -- train " + args + straight.string(), &err), 0) << err;
  HandJob job("lockstep_restart", "train " + args + restarted.string(), 3);
  ASSERT_TRUE(waitLines(restarted / "train.jsonl", 10, 120)) << job.errText(0);
  job.kill(2);
  const std::size_t at_kill = lines(restarted / "train.jsonl").size();
  const fs::path err_again = root() / "lockstep_restart_2_again.err";
  const pid_t again = spawn("train " + args + restarted.string(), jobVars(2, 3, job.port), err_again);
  EXPECT_EQ(waitExit(job.pids[0], 240), 0) << job.errText(0);
  EXPECT_EQ(waitExit(job.pids[1], 60), 0) << job.errText(1);
  EXPECT_EQ(waitExit(again, 60), 0) << emnav::readFile(err_again);
  EXPECT_LT(at_kill, 140u) << "the actor died too late to show anything";
  const std::string again_text = emnav::readFile(err_again);
  EXPECT_NE(again_text.find("continuing at batch "), std::string::npos) << again_text;
  expectSameRun(straight, restarted);
}

TEST(Distributed, AsyncThreeProcessesTrainTheLossDown) {
  const fs::path out = root() / "async3";
  std::string err;
  ASSERT_EQ(run("launch --nprocs 3 -- train " + inputs() +
                    " --iterations 160 --lr 0.005 --eval-every 0 --checkpoint-every 40 --distributed async --out " +
                    out.string(),
                &err),
            0)
      << err;
  const auto ls = lines(out / "train.jsonl");
  ASSERT_EQ(ls.size(), 160u);
  // Behaviour cloning on the teacher-forced half: the first ten updates against the last ten
  // (one process, --workers 2, goes from 1.27 to 1.08 in 60 updates at lr 0.003). Five runs
  // gave ratios of 0.71-0.78. At 80 updates they gave 0.76-0.91: the margin was too thin when
  // an actor started late and the learner trained on the other alone.
  const double first = meanOf(ls, 0, 10, "bc_loss"), last = meanOf(ls, 150, 160, "bc_loss");
  EXPECT_LT(last, 0.9 * first) << "bc_loss " << first << " -> " << last;
  EXPECT_EQ(ls.back()["iteration"], 160);
}

TEST(Distributed, AsyncKilledActorLeavesTheLearnerTraining) {
  const fs::path out = root() / "async_kill";
  HandJob job("async_kill",
              "train " + inputs() + " --iterations 120 --eval-every 0 --checkpoint-every 0 --distributed async --out " +
                  out.string(),
              3);
  ASSERT_TRUE(waitLines(out / "train.jsonl", 5, 120)) << job.errText(0);
  job.kill(2);
  const std::size_t at_kill = lines(out / "train.jsonl").size();
  // The learner trains on actor 1's trajectories to its last iteration, and both end well.
  EXPECT_EQ(waitExit(job.pids[0], 240), 0) << job.errText(0);
  EXPECT_EQ(waitExit(job.pids[1], 60), 0) << job.errText(1);
  const auto ls = lines(out / "train.jsonl");
  ASSERT_EQ(ls.size(), 120u);
  EXPECT_LT(at_kill, 100u) << "the actor died too late to show anything";
  EXPECT_TRUE(fs::is_regular_file(out / "checkpoints" / "last.pt"));
}

TEST(Distributed, AsyncRestartedLearnerResumesAndActorsReconnect) {
  // Enough updates that the learner is still training when it is killed: at the tiny model's
  // 10-20 ms an update, 40 could all pass between two polls on a loaded machine (CI saw it).
  const fs::path out = root() / "async_restart";
  const std::size_t updates = 300;
  HandJob job("async_restart",
              "train " + inputs() + " --iterations " + std::to_string(updates) +
                  " --eval-every 0 --checkpoint-every 5 --distributed async --out " + out.string(),
              3);
  ASSERT_TRUE(waitLines(out / "train.jsonl", 12, 120)) << job.errText(0);
  // Both actors connected first: on a loaded machine one may still be starting after 12
  // updates, and would then never lose the learner (CI saw it).
  for (int r = 1; r < 3; ++r)
    ASSERT_TRUE(waitFor([&] { return job.errText(r).find("connected to the learner") != std::string::npos; }, 120))
        << job.errText(r);
  job.kill(0);
  ASSERT_LT(lines(out / "train.jsonl").size(), updates) << "the job ended before the learner was killed";
  // A new learner resumes from last.pt; the actors, still running, reconnect to it.
  const fs::path err = root() / "async_restart_learner.err";
  const pid_t learner =
      spawn("train --resume --iterations " + std::to_string(updates) + " --distributed async --out " + out.string(),
            jobVars(0, 3, job.port), err);
  EXPECT_EQ(waitExit(learner, 240), 0) << emnav::readFile(err);
  for (int r = 1; r < 3; ++r) EXPECT_EQ(waitExit(job.pids[std::size_t(r)], 60), 0) << job.errText(r);
  // The log is whole: every iteration once, as an uninterrupted run's.
  const auto ls = lines(out / "train.jsonl");
  ASSERT_EQ(ls.size(), updates);
  for (std::size_t i = 0; i < ls.size(); ++i) EXPECT_EQ(ls[i]["iteration"], int(i) + 1);
  EXPECT_NE(job.errText(1).find("reconnecting"), std::string::npos) << job.errText(1) << "\n-- actor 2:\n"
                                                                    << job.errText(2) << "\n-- learner:\n"
                                                                    << emnav::readFile(err);
}

TEST(Distributed, LauncherStartsADeadActorAgain) {
  const fs::path out = root() / "async_relaunch", err_file = root() / "async_relaunch.err";
  const pid_t launcher =
      spawn("launch --nprocs 3 --max-restarts 1 -- train " + inputs() +
                " --iterations 80 --eval-every 0 --checkpoint-every 0 --distributed async --out " + out.string(),
            {}, err_file);
  ASSERT_TRUE(waitLines(out / "train.jsonl", 5, 120)) << emnav::readFile(err_file);
  const pid_t actor = childWithRank(launcher, 2);
  ASSERT_GT(actor, 0);
  ::kill(actor, SIGKILL);
  EXPECT_EQ(waitExit(launcher, 240), 0) << emnav::readFile(err_file);
  const std::string err = emnav::readFile(err_file);
  EXPECT_NE(err.find("emnav launch: rank 2 exited with status 137; starting it again (restart 1 of 1)"),
            std::string::npos)
      << err;
  EXPECT_EQ(lines(out / "train.jsonl").size(), 80u);
}

// Launching a finished job again: its learner resumes, has nothing to do and ends at once,
// perhaps before an actor has connected, which would then wait --job-timeout (an hour) for it.
// The launcher stops what still runs 30 s after rank 0 has finished well.
TEST(Distributed, LaunchingAFinishedAsyncJobAgainEnds) {
  const fs::path out = root() / "async_finished";
  const std::string cmd = "launch --nprocs 3 -- train " + inputs() +
                          " --iterations 4 --eval-every 0 --checkpoint-every 2 --distributed async --out " +
                          out.string();
  std::string err;
  ASSERT_EQ(run(cmd, &err), 0) << err;
  const fs::path err_file = root() / "async_finished.err";
  const pid_t again = spawn(cmd + " --resume", {}, err_file);
  EXPECT_EQ(waitExit(again, 150), 0) << emnav::readFile(err_file);
  EXPECT_EQ(lines(out / "train.jsonl").size(), 4u);
}

TEST(Distributed, AsyncNeedsAnActor) {
  std::string err;
  EXPECT_EQ(run("launch --nprocs 1 -- train " + inputs() + " --iterations 1 --distributed async --out " +
                    (root() / "no_actor").string(),
                &err),
            1);
  EXPECT_NE(err.find("needs a learner and at least one actor (WORLD_SIZE >= 2)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(root() / "no_actor"));
  EXPECT_EQ(run("train " + inputs() + " --iterations 1 --lockstep --out " + (root() / "no_job").string(), &err), 2);
  EXPECT_NE(err.find("--lockstep: only with --distributed"), std::string::npos) << err;
}

// --total-threads T: worker count N runs T / N threads a worker, in one invocation, so that its
// ratio compares the same total threads (issue #20's 2 x 1 against 1 x 2).
TEST(Distributed, BenchTrainSplitsTheTotalThreadsOverTheWorkers) {
  const fs::path out = root() / "bench_total";
  fs::create_directories(root());
  std::string err;
  ASSERT_EQ(
      run("bench train --presets small --batch 4 --iterations 1 --workers 1,2 --total-threads 2 --out " + out.string(),
          &err),
      0)
      << err;
  const auto j = nlohmann::json::parse(emnav::readFile(out / "bench_train.json"));
  ASSERT_EQ(j["results"].size(), 2u);
  EXPECT_EQ(j["results"][0]["workers"], 1);
  EXPECT_EQ(j["results"][0]["threads"], 2);
  EXPECT_EQ(j["results"][1]["workers"], 2);
  EXPECT_EQ(j["results"][1]["threads"], 1);
  EXPECT_NE(run("bench train --presets small --batch 4 --iterations 1 --workers 1,2 --total-threads 3", &err), 0);
  EXPECT_NE(err.find("--total-threads: 3 is not a positive multiple of the worker count 2"), std::string::npos) << err;
}

TEST(Distributed, BenchTrainMeasuresTheAsynchronousJobPerProcessCount) {
  const fs::path out = root() / "bench";
  fs::create_directories(root());
  std::string err;
  ASSERT_EQ(
      run("bench train --presets small --batch 4 --iterations 2 --threads 1 --processes 1,2 --out " + out.string(),
          &err),
      0)
      << err;
  const auto j = nlohmann::json::parse(emnav::readFile(out / "bench_train.json"));
  ASSERT_EQ(j["processes"].size(), 2u);
  const auto& one = j["processes"][0];
  const auto& two = j["processes"][1];
  EXPECT_EQ(one["processes"], 1);
  EXPECT_EQ(two["processes"], 2);
  EXPECT_EQ(two["actors"], 1);
  EXPECT_GT(one["episodes_per_second"].get<double>(), 0);
  EXPECT_GT(two["episodes_per_second"].get<double>(), 0);
  EXPECT_GT(two["learner_utilisation"].get<double>(), 0);
  EXPECT_LE(two["learner_utilisation"].get<double>(), 1.0 + 1e-9);
  // A parameter message holds every float of the model, plus names and shapes.
  const auto params = j["results"][0]["parameters"].get<std::int64_t>();
  EXPECT_GE(two["parameter_bytes"].get<std::int64_t>(), 4 * params);
  EXPECT_LT(two["parameter_bytes"].get<std::int64_t>(), 4 * params + 100000);
  // A trajectory is a few bytes a step (no observations): well under a kilobyte an episode.
  EXPECT_GT(two["trajectory_bytes_per_episode"].get<double>(), 12);
  EXPECT_LT(two["trajectory_bytes_per_episode"].get<double>(), 1024);
}
