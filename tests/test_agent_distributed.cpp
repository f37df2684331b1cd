// Multi-process training, synchronous mode (issue #20; agent/process_group.h, `emnav launch`,
// `emnav train --distributed sync`): 2 processes over loopback (c10d Gloo, a TCPStore) train
// exactly as `--workers 2` in one process, and a resumed job equals an uninterrupted one; a
// process that dies ends the job with an error instead of a hang; missing job variables are a
// one-line error. Inputs: 3 generated houses, their tasks and untrained 8-d features (the CLI).
#include "agent/checkpoint.h"
#include "agent/model.h"
#include "agent/training_run.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
  std::vector<std::string> args{EMNAV_BINARY, "launch", "--nprocs", "2", "--", "train"};
  std::istringstream flags(
      inputs() + " --iterations 100000 --eval-every 0 --checkpoint-every 0 --distributed sync --out " + out.string());
  for (std::string a; flags >> a;) args.push_back(a);
  const pid_t launcher = ::fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    std::FILE* e = std::fopen(err_file.c_str(), "w");
    if (e) ::dup2(::fileno(e), 2);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Wait until the job trains, then kill rank 1: the launcher's child whose RANK is 1.
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(out / "train.jsonl").size() < 3 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_GE(lines(out / "train.jsonl").size(), 3u) << "the job did not start training";
  pid_t rank1 = 0;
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
    if (env.find(std::string("\0RANK=1\0", 8)) != std::string::npos || env.rfind("RANK=1", 0) == 0)
      rank1 = pid_t(std::stol(name));
  }
  ASSERT_GT(rank1, 0) << "no process with RANK=1 under the launcher";
  ::kill(rank1, SIGKILL);
  // The launcher must end within the collective's failure and its 10 s grace, with an error.
  int st = 0;
  pid_t done = 0;
  const auto t1 = std::chrono::steady_clock::now();
  while ((done = ::waitpid(launcher, &st, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() - t1 < std::chrono::seconds(90))
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  if (done == 0) {
    ::kill(launcher, SIGKILL);
    ::waitpid(launcher, &st, 0);
    FAIL() << "the job hung after a process died";
  }
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) != 0);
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
