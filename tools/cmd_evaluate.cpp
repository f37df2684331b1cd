// `emnav evaluate`: greedy decoding of a trained run's checkpoint on one split, printed next to
// the random and shortest-path reference agents on the same episodes; writes
// OUT/{<task>_predictions.json, metrics.json, baselines.json, table.md, config.json}, OUT =
// RUN/eval/<split>_<checkpoint> by default. With --tasks/--features the episodes are another
// task folder's (e.g. imported houses: a zero-shot evaluation, tools/zero_shot.sh).
#include "agent/run/run_baselines.h"
#include "agent/run/run_evaluation.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "sim/eval/metrics_eval.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <cstdio>

namespace emnav::tools {
namespace {

struct EvaluateOptions {
  std::string run, split = "val_unseen", checkpoint = "best";
  std::string tasks, features, out;
  std::uint64_t seed = 1;
};

void runEvaluate(const EvaluateOptions& o) {
  const agent::EvalInputs inputs{o.tasks, o.features};
  const agent::RunSpec spec = agent::evaluationSpec(o.run, inputs);
  // Baselines first: they check the task files and graphs cheaply before the model loads.
  const auto baselines = agent::evaluateBaselines(spec, o.split, o.seed);
  const agent::RunEvaluation ev = agent::evaluateRun(o.run, o.split, o.checkpoint, true, inputs, o.out);
  nlohmann::json base = nlohmann::json::object();
  std::vector<std::pair<std::vector<std::string>, sim::EvalReport>> md;
  std::filesystem::path dir;
  for (const auto& [task, rep] : ev.reports) {
    const std::string ckpt =
        ev.checkpoints.at(task).filename().string() + " @" + std::to_string(ev.iterations.at(task));
    std::printf("%s %s (%s, checkpoint %s)\n", o.split.c_str(), task.c_str(),
                agent::runTaskFile(spec, task, o.split).c_str(), ckpt.c_str());
    std::vector<std::pair<std::string, sim::EvalReport>> rows = {{"agent", rep}};
    md.push_back({{o.split, task, "agent (" + ckpt + ")"}, rep});
    for (const auto& [name, b] : baselines.at(task)) {
      rows.emplace_back(name, b);
      md.push_back({{o.split, task, name}, b});
      base[task][name] = sim::reportToJson(b, false);
    }
    std::fputs(sim::formatTable(rows).c_str(), stdout);
    dir = ev.predictions.at(task).parent_path();
    std::printf("predictions: %s\n\n", ev.predictions.at(task).c_str());
  }
  if (!dir.empty()) {
    writeJsonAtomic(dir / "baselines.json", base);
    writeFileAtomic(dir / "table.md", sim::formatMarkdownTable({"split", "task", "agent"}, md));
    writeConfig(dir, "evaluate",
                {{"run", o.run},
                 {"split", o.split},
                 {"checkpoint", o.checkpoint},
                 {"seed", o.seed},
                 {"tasks", spec.tasks.string()},
                 {"features", spec.features.string()}});
    std::printf("metrics: %s\n", (dir / "metrics.json").c_str());
  }
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Greedy-decode a trained run (`emnav train --out RUN`) on one split and print PL, NE, SR, SPL, CLS, "
      "nDTW, NDH progress next to the random and shortest-path agents");
  cmd->add_option("--run", o->run, "training run folder")->required();
  cmd->add_option("--split", o->split, "split of the task folder (R2R_/NDH_<split>.json)")->capture_default_str();
  cmd->add_option("--checkpoint", o->checkpoint,
                  "best (best_<task>.pt, by val_unseen SPL / NDH progress; last.pt when none), selected (best.pt: one "
                  "checkpoint for every task, by the mean of val_unseen SPL and NDH progress / shortest's), last, or a "
                  "file")
      ->capture_default_str();
  cmd->add_option("--tasks", o->tasks,
                  "decode another `emnav gen-tasks` folder (R2R_/NDH_<split>.json, graphs/) instead of the run's "
                  "(needs --features and --out)");
  cmd->add_option("--features", o->features,
                  "view features of those houses from the run's CNN (`emnav features --vision RUN_CNN`)");
  cmd->add_option("--out", o->out, "output folder (replaced; default RUN/eval/<split>_<checkpoint>)");
  cmd->add_option("--seed", o->seed, "seed of the random baseline")->capture_default_str();
  cmd->callback([o] {
    // Another task folder's results never land among the run's own.
    if ((!o->tasks.empty() || !o->features.empty()) && (o->tasks.empty() || o->features.empty() || o->out.empty()))
      throw CLI::ValidationError("--tasks", "--tasks and --features go together, with --out");
    runEvaluate(*o);
  });
}

}  // namespace emnav::tools
