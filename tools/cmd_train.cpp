// `emnav train`: trains the multitask RCM agent (agent/run/training_run.h) on `emnav gen-tasks`
// output and cached view features; RUN/ gets config.json (the RunSpec, reusable with
// --config), vocab.json, checkpoints/, metrics.jsonl, train.jsonl and predictions/.
// `--task vln|ndh|vln,ndh` picks the tasks trained on: the issue's `--tasks vln,ndh` would
// clash with `--tasks DIR` (the task folder), so the task list is singular.
#include "agent/formats/config.h"
#include "agent/run/training_run.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"

#include <cstdio>
#include <memory>
#include <optional>

namespace emnav::tools {
namespace {

// What `emnav --help` says of the command.
const char* const kAbout =
    "Train the multitask RCM agent (VLN + NDH, environment classifier behind a gradient reversal) on "
    "`emnav gen-tasks` output and view features; writes RUN/{config.json, vocab.json, checkpoints/, "
    "metrics.jsonl, train.jsonl, predictions/}";

// The options that are no RunSpec field; the rest are RunSpec's flags (agent/run/training_run.h).
struct TrainOptions {
  std::string out, config;
  bool resume = false;
  std::string distributed;  // "" | "sync" | "async"
  agent::AsyncOptions async;
  int job_timeout = 3600;
};

// What a run without --config or --resume starts from, and what --help shows: RunSpec's
// defaults, but 1 LibTorch thread: under load 2 OpenMP threads were 5-12x slower here
// (docs/results/agent-notebook.md).
agent::RunSpec trainDefaults() {
  agent::RunSpec s;
  s.train.threads = 1;
  return s;
}

void runTrain(const TrainOptions& o, const FlagOverrides<agent::RunSpec>& flags, const CLI::App& cmd) {
  reexecForTraining();
  auto given = [&](const char* name) { return cmd.get_option(name)->count() > 0; };
  agent::RunSpec spec = trainDefaults();
  if (!o.config.empty()) {
    spec = agent::runSpecFromJson(readJson(o.config), o.config);
  } else if (o.resume) {
    const auto file = std::filesystem::path(o.out) / "config.json";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw Error(file.string(), "--resume: not a training run (no config.json)");
    spec = agent::runSpecFromJson(readJson(file), file.string());
  }
  // Flags override the config file; --preset brings its sizes, and --lr-final decays over the
  // whole run unless --lr-decay-iterations says otherwise.
  flags.applyTo(spec);
  if (given("--preset")) spec.train.model.applyPreset(spec.train.model.preset);
  if (given("--lr-final") && !given("--lr-decay-iterations")) spec.train.learner.lr_decay_iterations = spec.iterations;
  for (const auto& [name, value] : {std::pair<const char*, const std::filesystem::path*>{"--houses", &spec.houses},
                                    {"--tasks", &spec.tasks},
                                    {"--features", &spec.features}})
    if (value->empty()) throw CLI::ValidationError(name, "required (or give --config FILE)");

  std::optional<agent::DistributedJob> job;
  if (!o.distributed.empty()) {
    job.emplace();
    job->env = agent::JobEnvironment::fromEnvironment();
    job->mode = o.distributed == "async" ? agent::JobMode::kAsync : agent::JobMode::kSync;
    job->async = o.async;
    job->timeout_seconds = o.job_timeout;
    // One worker per process (sync: the job trains as `--workers WORLD_SIZE` does in one
    // process), or per actor (async: rank 0 learns).
    if (!given("--workers")) spec.train.workers = job->env.world_size - (job->mode == agent::JobMode::kAsync ? 1 : 0);
  } else {
    for (const char* f : {"--publish-every", "--max-queue", "--lockstep", "--job-timeout"})
      if (given(f)) throw CLI::ValidationError(f, "only with --distributed");
  }
  const agent::RunSummary s = agent::trainRun(spec, o.out, o.resume, job ? &*job : nullptr);
  if (job && job->env.rank != 0) return;  // rank 0 reports
  if (s.resumed_from >= 0)
    std::printf("resumed from iteration %lld (%s)\n", (long long)s.resumed_from,
                (std::filesystem::path(o.out) / "checkpoints" / "last.pt").c_str());
  std::printf("trained %lld iterations in %.1f s -> %s\n", (long long)s.iterations, s.seconds, o.out.c_str());
  for (const auto& [split, tasks] : s.last_metrics.items())
    for (const auto& [task, m] : tasks.items())
      std::printf("  %-10s %-3s SR %.3f SPL %.3f%s\n", split.c_str(), task.c_str(), m.value("sr", 0.0),
                  m.value("spl", 0.0),
                  m.contains("progress") ? (" progress " + std::to_string(m.value("progress", 0.0))).c_str() : "");
  for (const auto& [task, p] : s.best) std::printf("  best %s: %s\n", task.c_str(), p.c_str());
  if (!s.selected.empty())
    std::printf("  selected (every task): %s @%lld\n", s.selected.c_str(), (long long)s.selected_iteration);
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand("train", kAbout);
  cmd->add_option("--out", o->out, "run folder")->required();
  cmd->add_option("--config", o->config, "RunSpec JSON (e.g. an earlier RUN/config.json); flags override it");
  cmd->add_flag("--resume", o->resume, "continue RUN from checkpoints/last.pt (the inputs must match RUN/config.json)");
  cmd->add_option("--distributed", o->distributed,
                  "one of WORLD_SIZE processes (MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE; `emnav launch`). "
                  "sync: each runs one worker's shard, gradients all-reduced: the same run as --workers WORLD_SIZE "
                  "in one process. async: rank 0 learns (V-trace), ranks 1.. act with the parameters last "
                  "published and stream trajectories; an actor may die and rejoin. Rank 0 writes RUN")
      ->check(CLI::IsMember({"sync", "async"}));
  cmd->add_option("--publish-every", o->async.publish_every,
                  "async: the learner publishes its parameters every K updates")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--max-queue", o->async.max_queue, "async: an actor waits while this many of its batches wait unread")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--lockstep", o->async.lockstep,
                "async, deterministic: update j learns on every actor's batch j, which acted with update j-1's "
                "parameters (exactly one update of staleness; no fault tolerance)");
  cmd->add_option("--job-timeout", o->job_timeout, "seconds a process waits for a peer or the learner before failing")
      ->capture_default_str()
      ->check(CLI::Range(1, 86400));
  auto flags = std::make_shared<FlagOverrides<agent::RunSpec>>(*cmd, trainDefaults());
  cmd->callback([o, flags, cmd] { runTrain(*o, *flags, *cmd); });
}

}  // namespace emnav::tools
