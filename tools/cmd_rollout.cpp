// `emnav rollout`: headless rollouts of a policy (a reference agent or a predictions file;
// trained checkpoints once agent/ can run one on a house) that leave image logs: per step the
// agent's view with the candidate directions next to a top-down map, the 12 horizon views,
// episode.json with the metrics `emnav eval` computes, an animated GIF, and static HTML pages.
#include "assets/core/error.h"
#ifdef EMNAV_WITH_AGENT
#include "agent/run/run_policy.h"
#endif
#include "sim/rollout/rollout.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <cstdio>

namespace emnav::tools {
namespace {

struct RolloutOptions {
  std::string houses, graphs, tasks, run, baseline, predictions, out, ids, size = "320x240", outputs = "rgb";
  std::string ndh_path = "planner";
  int episodes = 0, map_size = 640, threads = 0;
  std::uint64_t seed = 1;
  bool continuous = false, no_gif = false;
};

void runRollout(const RolloutOptions& o) {
  const int given = int(!o.run.empty()) + int(!o.baseline.empty()) + int(!o.predictions.empty());
  if (given != 1)
    throw CLI::ValidationError("rollout", "give exactly one of --run RUN, --baseline NAME or --predictions FILE");
  if (!o.ids.empty() && o.episodes > 0)
    throw CLI::ValidationError("rollout", "give --episodes N or --ids LIST, not both");
#ifndef EMNAV_WITH_AGENT
  if (!o.run.empty())
    throw Error("--run " + o.run +
                ": rolling out trained checkpoints is not available yet; write the agent's "
                "predictions (R2R leaderboard JSON) and pass them with --predictions FILE");
#endif

  sim::RolloutConfig cfg;
  std::tie(cfg.width, cfg.height) = parseSize("--size", o.size);
  for (const auto& out : splitList(o.outputs)) {
    if (out == "rgb") continue;
    if (out == "depth")
      cfg.depth = true;
    else if (out == "semantic")
      cfg.semantic = true;
    else
      throw CLI::ValidationError("--outputs", "unknown output '" + out + "' (rgb, depth, semantic)");
  }
  cfg.continuous = o.continuous;
  cfg.map_size = o.map_size;
  cfg.threads = resolveThreads(o.threads);
  cfg.gif = !o.no_gif;

  sim::RolloutInput in;
  in.houses = o.houses;
  in.graphs = o.graphs;
  in.tasks = o.tasks;
  in.ndh_path = sim::parseNdhPath(o.ndh_path);
  in.episodes = o.episodes;
  in.ids = splitList(o.ids);

  std::unique_ptr<sim::RolloutPolicy> policy;
  if (!o.baseline.empty()) {
    sim::BaselineConfig bc;
    bc.seed = o.seed;
    policy = sim::makeBaselinePolicy(sim::parseBaseline(o.baseline), bc);
#ifdef EMNAV_WITH_AGENT
  } else if (!o.run.empty()) {
    policy = agent::makeRunPolicy(o.run, o.tasks, "best");  // greedy decoding of best_<task>.pt
#endif
  } else {
    policy = sim::makePredictionsPolicy(o.predictions, sim::loadTaskFile(o.tasks, in.ndh_path).tasks);
  }
  const nlohmann::json options = {{"houses", o.houses},
                                  {"graphs", o.graphs},
                                  {"tasks", o.tasks},
                                  {"run", o.run},
                                  {"baseline", o.baseline},
                                  {"predictions", o.predictions},
                                  {"episodes", o.episodes},
                                  {"ids", o.ids},
                                  {"size", o.size},
                                  {"seed", o.seed},
                                  {"continuous", o.continuous},
                                  {"outputs", o.outputs},
                                  {"map_size", o.map_size},
                                  {"threads", cfg.threads},
                                  {"ndh_path", o.ndh_path},
                                  {"gif", cfg.gif},
                                  {"out", o.out}};
  const sim::RolloutSummary s = sim::runRollouts(
      in, *policy, cfg, o.out, [&](const std::filesystem::path& tmp) { writeConfig(tmp, "rollout", options); });
  const auto& m = s.report.mean;
  std::printf("%d episodes, %d steps in %.2f s (%.1f steps/s, %dx%d, %d workers): SR %.3f SPL %.3f PL %.2f m\n",
              s.episodes, s.steps, s.seconds, s.seconds > 0 ? s.steps / s.seconds : 0.0, cfg.width, cfg.height,
              cfg.threads, m.sr, m.spl, m.pl);
  std::printf("wrote %s/index.html\n", o.out.c_str());
}

}  // namespace

void addRolloutCommand(CLI::App& app) {
  auto o = std::make_shared<RolloutOptions>();
  CLI::App* cmd = app.add_subcommand(
      "rollout",
      "Roll out a policy headless and write image logs: per-step views with candidates and a top-down "
      "map, panoramas, episode.json with metrics, a GIF, and index.html over all episodes");
  cmd->add_option("--houses", o->houses, "folder of houses (<scan>/house.glb, as `emnav gen-houses` writes)")
      ->required();
  cmd->add_option("--tasks", o->tasks, "R2R or NDH task file")->required();
  cmd->add_option("--graphs", o->graphs,
                  "folder of <scan>_connectivity.json (default: HOUSES/<scan>/, "
                  "HOUSES/graphs/, then the task file's graphs/ folder)");
  cmd->add_option("--run", o->run,
                  "a training run's folder: its best checkpoint decodes the tasks (agent builds only)");
  cmd->add_option("--baseline", o->baseline,
                  "a reference agent: shortest, reference (walks the episode's path), random (R2R's) or stop")
      ->check(CLI::IsMember({"shortest", "reference", "random", "stop"}));
  cmd->add_option("--predictions", o->predictions, "predictions file (R2R leaderboard format)");
  cmd->add_option("--episodes", o->episodes, "roll out the first N episodes (0 = all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--ids", o->ids, "roll out these episode ids (comma-separated)");
  cmd->add_option("--size", o->size, "the agent's view WxH; step images are (W+H)xH")->capture_default_str();
  cmd->add_option("--map-size", o->map_size, "map.png size in pixels")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the random baseline")->capture_default_str();
  cmd->add_flag("--continuous", o->continuous, "move with the capsule agent (collisions, sliding) between viewpoints");
  cmd->add_option("--outputs", o->outputs, "panorama strips to write: rgb[,depth][,semantic]")->capture_default_str();
  cmd->add_option("--ndh-path", o->ndh_path, "NDH reference path: planner, player or trusted")
      ->check(CLI::IsMember({"planner", "player", "trusted"}))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "episode workers (0 = all cores)")->capture_default_str();
  cmd->add_flag("--no-gif", o->no_gif, "skip the animated GIF");
  cmd->add_option("--out", o->out, "output folder (replaced)")->required();
  cmd->callback([o] { runRollout(*o); });
}

}  // namespace emnav::tools
