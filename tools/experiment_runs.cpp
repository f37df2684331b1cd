#include "tools/experiment_runs.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>

extern char** environ;

namespace fs = std::filesystem;

namespace emnav::tools {

namespace {

nlohmann::json record(const ExperimentRun& r) { return {{"settings", agent::toJson(r.spec)}, {"data", r.data}}; }

fs::path recordFile(const ExperimentRun& r) { return r.dir / "experiment.json"; }
fs::path finishedFile(const ExperimentRun& r) { return r.dir / "finished.json"; }

std::string lastLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  // Progress bars redraw with carriage returns: keep the text after the last one.
  if (const auto cr = last.rfind('\r'); cr != std::string::npos) last = last.substr(cr + 1);
  return last.empty() ? "(no output)" : last;
}

// The first key where two flattened JSON values differ: "'settings/train/seed' was 1, now 2".
std::string firstDifference(const nlohmann::json& was, const nlohmann::json& now) {
  const auto a = was.flatten(), b = now.flatten();
  auto name = [](const std::string& pointer) { return "'" + pointer.substr(1) + "'"; };
  for (auto it = b.begin(); it != b.end(); ++it) {
    const auto o = a.find(it.key());
    if (o == a.end() || *o != *it)
      return name(it.key()) + " was " + (o == a.end() ? "absent" : o->dump()) + ", now " + it->dump();
  }
  for (auto it = a.begin(); it != a.end(); ++it)
    if (!b.contains(it.key())) return name(it.key()) + " was " + it->dump() + ", now absent";
  return "";
}

struct Child {
  pid_t pid = -1;
  const ExperimentRun* run = nullptr;
  std::chrono::steady_clock::time_point start;
};

Child startTraining(const ExperimentRun& r, bool resume, int stop_after) {
  writeJsonAtomic(r.dir / "spec.json", agent::toJson(r.spec));
  std::vector<std::string> args = {"emnav", "train",       "--config", (r.dir / "spec.json").string(),
                                   "--out", r.dir.string()};
  if (resume) args.push_back("--resume");
  if (stop_after > 0 && stop_after < r.spec.iterations)
    args.insert(args.end(), {"--iterations", std::to_string(stop_after)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (r.dir / "train.log").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  Child c;
  c.run = &r;
  c.start = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&c.pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw Error(r.dir.string(), "could not start `emnav train`");
  return c;
}

}  // namespace

RunState runState(const ExperimentRun& r) {
  std::error_code ec;
  if (!fs::exists(r.dir, ec)) return RunState::kNew;
  if (!fs::exists(recordFile(r), ec)) {
    if (fs::exists(r.dir / "config.json", ec))
      throw Error(r.dir.string(), "holds a training run that `emnav experiment` did not start (no experiment.json)");
    return RunState::kNew;
  }
  nlohmann::json was = readJson(recordFile(r));
  // Read through RunSpec, so that a setting added to emnav after the run started counts as its
  // default: the behaviour the run trained with.
  if (was.contains("settings"))
    was["settings"] = agent::toJson(agent::runSpecFromJson(was["settings"], recordFile(r).string()));
  const std::string diff = firstDifference(was, record(r));
  if (!diff.empty())
    throw Error(r.dir.string(), "refusing to resume: its " + diff + " (remove the folder to train it again)");
  if (fs::exists(finishedFile(r), ec)) return RunState::kFinished;
  return fs::exists(r.dir / "checkpoints" / "last.pt", ec) ? RunState::kInterrupted : RunState::kNew;
}

std::vector<const ExperimentRun*> trainRuns(const std::vector<ExperimentRun>& runs, int jobs, int stop_after) {
  std::vector<const ExperimentRun*> finished, todo;
  std::map<const ExperimentRun*, RunState> state;
  for (const auto& r : runs) {  // every folder is checked before anything trains
    state[&r] = runState(r);
    if (state[&r] == RunState::kFinished)
      finished.push_back(&r);
    else
      todo.push_back(&r);
  }
  for (const auto* r : finished) std::printf("  done     %s\n", r->key.c_str());
  std::map<pid_t, Child> running;
  std::size_t next = 0, started = 0;
  auto reap = [&] {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) return;
    const Child c = running.at(pid);
    running.erase(pid);
    const ExperimentRun& r = *c.run;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      for (auto& [p, other] : running) ::waitpid(p, nullptr, 0);  // the others finish their work first
      throw Error(r.dir.string(), "`emnav train` failed: " + lastLine(r.dir / "train.log"));
    }
    const int reached = readJson(r.dir / "config.json").value("iterations", 0);
    if (reached >= r.spec.iterations) {
      writeJsonAtomic(finishedFile(r), {{"iterations", reached}, {"seconds_last_invocation", secs}});
      finished.push_back(&r);
      std::printf("  finished %s (%.0f s)\n", r.key.c_str(), secs);
    } else {
      std::printf("  stopped  %s at iteration %d of %d (--stop-after-iterations; rerun to resume)\n", r.key.c_str(),
                  reached, r.spec.iterations);
    }
    std::fflush(stdout);
  };
  while (next < todo.size() || !running.empty()) {
    if (next < todo.size() && int(running.size()) < jobs) {
      const ExperimentRun& r = *todo[next++];
      const bool resume = state[&r] == RunState::kInterrupted;
      if (!resume) {
        fs::remove_all(r.dir);
        fs::create_directories(r.dir);
        writeJsonAtomic(recordFile(r), record(r));
      }
      std::printf("  [%zu/%zu] %s %s\n", ++started, todo.size(), resume ? "resuming" : "training", r.key.c_str());
      std::fflush(stdout);
      Child c = startTraining(r, resume, stop_after);
      running[c.pid] = c;
      continue;
    }
    reap();
  }
  return finished;
}

}  // namespace emnav::tools
