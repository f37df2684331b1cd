// `emnav demo`: the main job, from nothing to a trained agent and a report in one command.
// Stages (each reused on a second run when its inputs and options are unchanged):
//   DIR/houses    `emnav gen-houses` (60 train, 20 val_unseen, 30 test by default: `emnav
//                 experiment`'s data, so its MT-RCM + EnvAg runs are the demo's)
//   DIR/tasks     `emnav gen-tasks`: nav graphs (DIR/tasks/graphs), VLN and NDH episodes
//   DIR/features  view CNN pre-trained on the train houses' renders, features of every view
//   DIR/run       MT-RCM + EnvAg trained on VLN and NDH at once (agent/run/training_run.h)
//   DIR/summary.json  agent vs random, shortest and reference on val_seen, val_unseen and test, both tasks:
//                 one agent (RUN/checkpoints/best.pt, chosen on val_unseen by the mean of VLN
//                 SPL and NDH progress / shortest's), its targets checked on test, which no
//                 selection or tuning reads
// The first two stages run the very subcommands a user would (same code, same outputs).
#include "agent/run/run_baselines.h"
#include "agent/run/run_dir.h"
#include "agent/run/run_evaluation.h"
#include "agent/run/training_run.h"
#include "agent/vision/vision_features.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "scenes/house_lighting.h"
#include "scenes/house_style.h"
#include "scenes/layouts.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/config_flags.h"
#include "tools/data_stages.h"
#include "tools/demo_training.h"
#include "tools/stage_log.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace emnav::tools {
namespace {

// What `emnav --help` says of the command.
const char* const kAbout =
    "The main job: generate houses, nav graphs, renders and view features, VLN and NDH tasks; train the "
    "multitask environment-agnostic agent; evaluate it against the random and shortest-path agents; "
    "print the table and write DIR/summary.json. Work already done is reused.";

namespace fs = std::filesystem;

struct DemoOptions {
  std::string out = "emnav-demo";
  // 60 train houses rather than the example of 18: with 18 the agent and the view CNN
  // learnt the houses rather than the task (val_unseen VLN SR 0.26 with 18 train houses, 0.31
  // with 48, same features and training; notes in docs/results/agent-notebook.md). 20 val_unseen and 30 test
  // houses rather than 6 and 6: on 6 the targets' check swung by more than their margin (the
  // experiment's 30 test houses, issue #19). Costs about 4 more minutes than 48/6/6.
  HouseCounts houses;
  std::uint64_t seed = 1;  // of every stage
  // The training stage: its iterations, evaluations, learning rate, sizes, workers, ... (the
  // flags below set some; runDemo adds the inputs and the rest).
  agent::RunSpec run = demoTraining();
  std::string view_size = "64x48";
  int vision_epochs = -1;  // -1: the features stage's default
  int threads = 2;         // rendering
  int torch_threads = 1;   // LibTorch in agent training: its small ops gain nothing from a second thread
  // The view CNN's LibTorch threads: 2 with OMP_WAIT_POLICY=passive (set by the demo's re-exec),
  // pre-training 1.4x and features 1.75x faster than 1 on 2 cores (docs/results/README.md).
  int cnn_threads = 2;
  // 8 dialogs per house rather than 4: with the learning-rate decay, val_unseen NDH progress
  // 3.65 m of the shortest agent's 7.82 against 3.22 of 7.41, VLN SR unchanged (0.372 against
  // 0.367; docs/results/agent-notebook.md "Tuning, round 3").
  int vln_per_house = 20, ndh_per_house = 8;
  bool force = false;
};

// The demo's options, once: the key in DIR/config.json and the flag (config_flags.h).
template <class V>
void visitFields(V& v, DemoOptions& o) {
  agent::RunSpec& run = o.run;
  v("out", o.out, Flag("--out", "output folder"));
  v("train_houses", o.houses.train, Flag("--train-houses", "generated train houses").range(1, 10000));
  v("val_houses", o.houses.val_unseen,
    Flag("--val-houses", "generated val_unseen houses (checkpoint selection)").range(1, 10000));
  v("test_houses", o.houses.test, Flag("--test-houses", "generated test houses (the targets)").range(1, 10000));
  v("generator", o.houses.generator,
    Flag("--generator",
         "floor plans: homes (L/T/U footprints, open plans, turning corridors, 1-3 storeys with stairs; `emnav "
         "gen-houses --generator`) or classic (a rectangle cut by a straight hallway: the earlier demos and "
         "experiments)")
        .choices(scenes::floorPlanGenerators()));
  v("furniture", o.houses.furniture,
    Flag("--furniture",
         "procedural (boxy pieces built from parts) or catalog (models people made, from Sweet Home 3D's catalogs; "
         "`emnav gen-houses --furniture`)")
        .choices({"procedural", "catalog"}));
  v("walls", o.houses.walls,
    Flag("--walls",
         "wall paints: saturated, homes (mostly white and pale) or textured (homes, tiled bathrooms, some rooms "
         "papered; `emnav gen-houses --walls`)")
        .choices(scenes::wallPaletteNames()));
  v("light", o.houses.light,
    Flag("--light", "flat (a headlight) or homes (windows and ceiling lamps, baked; `emnav gen-houses --light`)")
        .choices(scenes::lightNames()));
  v("seed", o.seed, Flag("--seed", "seed of every stage"));
  v("iterations", run.iterations, Flag("--iterations", "training iterations").positive());
  v("eval_every", run.eval_every,
    Flag("--eval-every", "evaluate (and keep the best checkpoint) every N iterations").positive());
  v("ndh_inputs", run.ndh_inputs,
    Flag("--ndh-inputs", "dialog parts the agent reads (`emnav train --ndh-inputs`)").choices(sim::ndhInputsNames()));
  v("lr_final", run.train.learner.lr_final_fraction,
    Flag("--lr-final", "learning rate at the last iteration, as a fraction of the first (1 = constant)")
        .range(1e-6, 1.0));
  v("batch_size", run.train.batch_size, Flag("--batch-size", "episodes per iteration").positive());
  v("preset", run.train.model.preset, Flag("--preset", "model size").choices({"small", "paper"}));
  v("view_size", o.view_size, Flag("--view-size", "size of each of the 36 rendered views (WxH)"));
  v("vision_epochs", o.vision_epochs, Flag("--vision-epochs", "view CNN pre-training epochs (-1: the default)"));
  v("vln_per_house", o.vln_per_house, Flag("--vln-per-house", "VLN paths per house").positive());
  v("ndh_per_house", o.ndh_per_house, Flag("--ndh-per-house", "NDH dialogs per house").positive());
  v("threads", o.threads, Flag("--threads", "rendering threads").positive());
  v("torch_threads", o.torch_threads, Flag("--torch-threads", "LibTorch threads of agent training").positive());
  v("cnn_threads", o.cnn_threads,
    Flag("--cnn-threads", "LibTorch threads of the view CNN (pre-training, features)").positive());
  v("workers", run.train.workers,
    Flag("--workers", "agent training: data-parallel worker threads (each a model replica)").positive());
  v("candidate_context", run.train.model.candidate_context,
    Flag("--candidate-context,!--no-candidate-context",
         "on by default: action scores see each direction's left/right neighbours (not in the paper; "
         "--no-candidate-context gives the paper's scores)"));
  v("force", o.force, Flag("--force", "redo every stage"));
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void banner(int k, const char* what) {
  std::printf("\n== %d/5 %s\n", k, what);
  std::fflush(stdout);
}

nlohmann::json metricsOnly(const sim::EvalReport& r) { return sim::reportToJson(r, false); }

void runDemo(const DemoOptions& o) {
  reexecForTraining(true);  // the CNN and the training stage run in this process
  const fs::path dir(o.out);
  if (fs::exists(dir) && !fs::is_directory(dir)) throw Error(o.out, "exists and is not a folder");
  fs::create_directories(dir);
  StageLog stages(dir / "stages.json");
  nlohmann::json timings = nlohmann::json::object();
  bool upstream_changed = o.force;

  // 1. Houses.
  banner(1, "houses");
  auto t0 = Clock::now();
  const fs::path houses = dir / "houses";
  const nlohmann::json house_args = genHousesArgs(o.houses, o.seed, houses, o.threads);
  runStage(stages, "houses", house_args, houses, houses / "houses.json", addGenHousesCommand, upstream_changed);
  timings["houses"] = secondsSince(t0);

  // 2. Graphs and tasks.
  banner(2, "nav graphs and VLN / NDH tasks");
  t0 = Clock::now();
  const fs::path tasks = dir / "tasks";
  const nlohmann::json task_args = genTasksArgs(houses, tasks, o.seed, o.vln_per_house, o.ndh_per_house, o.threads);
  runStage(stages, "tasks", task_args, tasks, tasks / "config.json", addGenTasksCommand, upstream_changed);
  timings["tasks"] = secondsSince(t0);

  // 3. Vision features (buildFeatures reuses its own output when inputs and config match).
  banner(3, "renders, view CNN pre-training (train houses only), features");
  t0 = Clock::now();
  agent::VisionTrainConfig vc = demoVision();
  std::tie(vc.net.width, vc.net.height) = parseSize("--view-size", o.view_size);
  if (o.vision_epochs >= 0) vc.epochs = o.vision_epochs;
  vc.seed = o.seed;
  vc.threads = o.threads;
  vc.torch_threads = o.cnn_threads;
  const agent::FeatureBuildResult feats = agent::buildFeatures(houses, tasks / "graphs", dir / "features", vc);
  std::printf("%s %s\n", feats.reused ? "reusing" : "wrote", feats.features.c_str());
  if (!feats.reused) upstream_changed = true;
  timings["features"] = secondsSince(t0);

  // 4. Training.
  banner(4, "training MT-RCM + EnvAg on VLN and NDH");
  t0 = Clock::now();
  agent::RunSpec spec = o.run;
  spec.houses = houses;
  spec.tasks = tasks;
  spec.features = feats.features;
  // What the demo's flags decide besides the fields they set.
  spec.train.model.applyPreset(spec.train.model.preset);
  spec.train.seed = o.seed;
  spec.train.threads = o.torch_threads;
  spec.train.learner.lr_decay_iterations = spec.train.learner.lr_final_fraction < 1 ? spec.iterations : 0;
  spec.eval_every = std::min(spec.eval_every, spec.iterations);
  spec.checkpoint_every = std::max(1, std::min(100, spec.iterations));
  const fs::path run = dir / "run";
  const nlohmann::json run_args = agent::toJson(spec);
  const bool run_done = !upstream_changed && stages.upToDate("run", run_args, run / "config.json");
  agent::RunSummary trained;
  if (run_done) {
    std::printf("reusing %s\n", run.c_str());
  } else {
    // Same inputs as a run that was interrupted: continue it; otherwise start afresh.
    const bool resume =
        !upstream_changed && stages.upToDate("run_started", run_args, agent::RunDir(run).lastCheckpoint());
    if (!resume && fs::exists(run)) fs::remove_all(run);
    stages.record("run_started", run_args);
    trained = agent::trainRun(spec, run, resume);
    stages.record("run", run_args);
    std::printf("trained %lld iterations in %.0f s\n", static_cast<long long>(trained.iterations), trained.seconds);
  }
  timings["train"] = secondsSince(t0);

  // 5. Evaluation: the run's one selected checkpoint against the reference agents, same episodes.
  banner(5, "evaluation on val_seen, val_unseen and test (best.pt)");
  t0 = Clock::now();
  nlohmann::json summary;
  std::vector<std::pair<std::string, sim::EvalReport>> rows;
  for (const std::string split : {"val_seen", "val_unseen", "test"}) {
    const agent::RunEvaluation ev = agent::evaluateRun(run, split, "selected", true);
    const auto baselines = agent::evaluateBaselines(spec, split, o.seed);
    for (const auto& [task, report] : ev.reports) {
      summary[split][task]["agent"] = metricsOnly(report);
      rows.emplace_back(split + " " + task + " agent", report);
      for (const auto& [name, rep] : baselines.at(task)) {
        summary[split][task][name] = metricsOnly(rep);
        rows.emplace_back(split + " " + task + " " + name, rep);
      }
      summary["predictions"][split][task] = ev.predictions.at(task).string();
    }
  }
  timings["evaluate"] = secondsSince(t0);
  double total = 0;
  for (const auto& [k, v] : timings.items()) total += v.get<double>();
  timings["total"] = total;

  std::printf("\n");
  std::fputs(sim::formatTable(rows).c_str(), stdout);

  // The targets, on the test houses (nothing was selected or tuned on them).
  nlohmann::json targets;
  const auto& vu = summary["test"];
  if (vu.contains("vln")) {
    const double a = vu["vln"]["agent"]["sr"], r = vu["vln"]["random"]["sr"];
    targets["vln_sr_vs_random"] = {
        {"agent", a}, {"random", r}, {"ratio", r > 0 ? a / r : 0.0}, {"met", a > 0 && a >= 3 * r}};
    std::printf("VLN test SR: agent %.3f, random %.3f (target: at least 3x random) %s\n", a, r,
                a > 0 && a >= 3 * r ? "met" : "NOT met");
  }
  if (vu.contains("ndh")) {
    const double a = vu["ndh"]["agent"]["progress"], s = vu["ndh"]["shortest"]["progress"];
    targets["ndh_progress_vs_shortest"] = {
        {"agent", a}, {"shortest", s}, {"ratio", s > 0 ? a / s : 0.0}, {"met", a >= 0.5 * s}};
    std::printf("NDH test goal progress: agent %.2f m, shortest %.2f m (target: at least half) %s\n", a, s,
                a >= 0.5 * s ? "met" : "NOT met");
    // Not a target: what walking the oracle's planner paths exactly gives, the most an agent
    // trained on them reaches; where goals lie beyond the 5 edges an answer describes (other
    // storeys), under half of the shortest agent's progress.
    const double f = vu["ndh"]["reference"]["progress"];
    summary["bounds"]["ndh_progress_vs_reference"] = {{"agent", a}, {"reference", f}, {"ratio", f > 0 ? a / f : 0.0}};
    std::printf(
        "  (walking the oracle's planner paths exactly: %.2f m, %.0f %% of the shortest agent's; the agent %.0f %% of "
        "that)\n",
        f, s > 0 ? 100 * f / s : 0.0, f > 0 ? 100 * a / f : 0.0);
  }
  targets["split"] = "test";
  summary["targets"] = targets;
  summary["checkpoint"] = (run / "checkpoints" / "best.pt").string();
  summary["timings_s"] = timings;
  summary["paths"] = {{"houses", houses.string()},
                      {"plans", (houses / "*" / "plan.png").string()},
                      {"tasks", tasks.string()},
                      {"graphs", (tasks / "graphs").string()},
                      {"features", feats.features.string()},
                      {"vision_model", feats.model.string()},
                      {"vision_report", (dir / "features" / "vision_report.json").string()},
                      {"run", run.string()},
                      {"metrics", (run / "metrics.jsonl").string()}};
  summary["run"] = run_args;
  writeJsonAtomic(dir / "summary.json", summary);
  writeConfig(dir, "demo", fieldsToJson(o));

  std::printf(
      "\ntime: houses %.0f s, tasks %.0f s, features %.0f s, training %.0f s, evaluation %.0f s, total %.0f s\n",
      timings["houses"].get<double>(), timings["tasks"].get<double>(), timings["features"].get<double>(),
      timings["train"].get<double>(), timings["evaluate"].get<double>(), total);
  std::printf("wrote:\n");
  for (const auto& [k, v] : summary["paths"].items())
    std::printf("  %-14s %s\n", k.c_str(), v.get<std::string>().c_str());
  std::printf("  %-14s %s\n", "summary", (dir / "summary.json").c_str());
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand("demo", kAbout);
  addFlags(*c, *o);
  c->callback([o] { runDemo(*o); });
}

}  // namespace emnav::tools
