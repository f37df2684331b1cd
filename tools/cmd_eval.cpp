// `emnav eval`: scores R2R-leaderboard predictions (or a reference agent's) on an R2R or NDH
// task file with the official metrics, prints a table and writes the means and per-episode
// values as JSON.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "sim/eval/baseline.h"
#include "sim/eval/metrics_eval.h"
#include "sim/nav/connectivity.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <cstdio>
#include <filesystem>
#include <set>

namespace emnav::tools {
namespace {

struct EvalOptions {
  std::string tasks, graphs, predictions, out, baseline, save_predictions;
  std::string ndh_path = "planner";
  std::uint64_t seed = 1;
  double success_distance = 3.0;
  bool allow_missing = false;
  bool no_per_episode = false;
};

void runEval(const EvalOptions& o) {
  if (o.predictions.empty() == o.baseline.empty())
    throw CLI::ValidationError("eval", "give exactly one of --predictions FILE or --baseline NAME");
  const sim::TaskFile tf = sim::loadTaskFile(o.tasks, sim::parseNdhPath(o.ndh_path));
  std::set<std::string> scans;
  for (const auto& t : tf.tasks) scans.insert(t.scan);
  const auto loaded = sim::loadGraphs(o.graphs, {scans.begin(), scans.end()});
  const sim::GraphMap graphs(loaded.begin(), loaded.end());
  sim::validateTaskFile(tf, graphs);

  std::vector<sim::Prediction> preds;
  std::string source;
  if (!o.baseline.empty()) {
    sim::BaselineConfig bc;
    bc.seed = o.seed;
    preds = sim::runBaseline(sim::parseBaseline(o.baseline), tf.tasks, graphs, bc);
    source = "baseline " + o.baseline;
  } else {
    preds = sim::readPredictions(o.predictions);
    source = o.predictions;
  }
  sim::MetricsConfig mc;
  mc.success_distance = o.success_distance;
  const sim::EvalReport rep = sim::evaluatePredictions(tf.tasks, graphs, preds, source, mc, o.allow_missing);

  std::string name = o.baseline.empty() ? std::filesystem::path(o.predictions).stem().string() : o.baseline;
  std::printf("%s (%s, %s)\n", o.tasks.c_str(), sim::taskKindName(tf.kind), source.c_str());
  std::fputs(sim::formatTable({{name, rep}}).c_str(), stdout);
  if (rep.missing) std::printf("(%d episodes without a prediction were skipped)\n", rep.missing);

  // Everything is computed before anything is written: on error nothing is left behind.
  if (!o.save_predictions.empty()) sim::writePredictions(o.save_predictions, preds, tf.kind);
  if (!o.out.empty()) {
    nlohmann::json j = sim::reportToJson(rep, !o.no_per_episode);
    j["tasks"] = o.tasks;
    j["predictions"] = source;
    writeJsonAtomic(o.out, j);
    const auto dir = std::filesystem::path(o.out).parent_path();
    writeConfig(dir.empty() ? "." : dir, "eval",
                {{"tasks", o.tasks},
                 {"graphs", o.graphs},
                 {"predictions", o.predictions},
                 {"baseline", o.baseline},
                 {"out", o.out},
                 {"save_predictions", o.save_predictions},
                 {"ndh_path", o.ndh_path},
                 {"seed", o.seed},
                 {"success_distance", o.success_distance},
                 {"allow_missing", o.allow_missing}});
  }
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Score R2R-leaderboard predictions [{instr_id, trajectory: [[viewpoint, heading, elevation], ...]}] "
      "on an R2R or NDH task file: PL, NE, SR, OSR, SPL, CLS, nDTW, SDTW (and NDH goal progress)");
  cmd->add_option("--tasks", o->tasks, "R2R or NDH task file (R2R_<split>.json, NDH_<split>.json)")->required();
  cmd->add_option("--graphs", o->graphs, "folder of <scan>_connectivity.json files (emnav's or Matterport's)")
      ->required();
  cmd->add_option("--predictions", o->predictions,
                  "predictions file (R2R leaderboard format; NDH: instr_id or inst_idx)");
  cmd->add_option("--baseline", o->baseline,
                  "score a reference agent instead: shortest, reference (walks the episode's path: NDH's planner "
                  "path), random (R2R's) or stop")
      ->check(CLI::IsMember({"shortest", "reference", "random", "stop"}));
  cmd->add_option("--out", o->out, "write mean and per-episode metrics as JSON here (config.json next to it)");
  cmd->add_option("--save-predictions", o->save_predictions, "write the baseline's predictions here");
  cmd->add_option("--seed", o->seed, "seed of the random baseline")->capture_default_str();
  cmd->add_option("--ndh-path", o->ndh_path, "NDH reference path: planner, player or trusted (CVDN's path_type)")
      ->check(CLI::IsMember({"planner", "player", "trusted"}))
      ->capture_default_str();
  cmd->add_option("--success-distance", o->success_distance, "success radius in metres")->capture_default_str();
  cmd->add_flag("--allow-missing", o->allow_missing, "score only the episodes that have a prediction");
  cmd->add_flag("--no-per-episode", o->no_per_episode, "write only the means");
  cmd->callback([o] { runEval(*o); });
}

}  // namespace emnav::tools
