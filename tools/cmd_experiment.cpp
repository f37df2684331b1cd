// `emnav experiment --plan NAME --out DIR [--seeds 1,2,3] [--jobs N]`: the paper's
// experiments with one protocol. Layout of DIR:
//   DIR/data/{houses,tasks,features}  made once (as `emnav demo` makes them) and shared by every run
//   DIR/runs/<settings>-seed<S>/       one training run per configuration x seed (experiment_runs.h)
//   DIR/results.csv                    every run's best.pt (one checkpoint for every task) on
//                                      val_seen, val_unseen and test, plus the reference agents
//   DIR/tables.md                      the plan's tables and claims, computed from results.csv
//   DIR/plots/*.png                    tools/plot_experiment.py (Debian's python3-matplotlib)
// A rerun skips finished runs, resumes interrupted ones and refuses runs whose settings or data
// changed; evaluations of finished runs are reused.
#include "agent/experiment/experiment_doc.h"
#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_results.h"
#include "agent/experiment/experiment_tables.h"
#include "agent/run/run_baselines.h"
#include "agent/run/run_evaluation.h"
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
#include "tools/experiment_runs.h"
#include "tools/stage_log.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct ExperimentOptions {
  // Empty: the protocol's seeds, fixed before running (EXPERIMENTS.md): 1-5 for the
  // configurations of the table1 and env plans, whose claims are the paper's headline, 1-3 for
  // the others.
  std::string plan, out, seeds;
  int jobs = 1;
  // data_stages.h's defaults, the demo's: 20 val_unseen and 30 test houses, so that the
  // house-resampling intervals can resolve differences of a few points (issue #19).
  HouseCounts houses;
  // A data seed that neither the demo (seed 1) nor any tuning nor the generated world's
  // development used (EXPERIMENTS.md lists those), so that the reported houses are unseen by
  // every choice made; `--data-seed 1` gives the demo's development data.
  std::uint64_t data_seed = 271828;
  int vln_per_house = 20, ndh_per_house = 8;  // the demo's
  std::string view_size = "64x48";
  int vision_epochs = -1;
  int threads = 2, torch_threads = 1, cnn_threads = 2, workers = 2;
  int iterations = 3000, eval_every = 250, batch_size = 32;
  int stop_after = 0;
  // --update-doc: rewrite (or --check) a document's marked sections from a results file instead.
  std::string update_doc, results;
  bool check = false;
};

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct SharedData {
  fs::path houses, tasks, features;
  nlohmann::json fingerprint;
};

// Houses, graphs + tasks and features, each reused when made with the same arguments.
SharedData makeData(const ExperimentOptions& o, const fs::path& dir) {
  fs::create_directories(dir);
  StageLog stages(dir / "stages.json");
  bool changed = false;
  SharedData d;
  d.houses = dir / "houses", d.tasks = dir / "tasks";
  const nlohmann::json house_args = genHousesArgs(o.houses, o.data_seed, d.houses, o.threads);
  const nlohmann::json task_args =
      genTasksArgs(d.houses, d.tasks, o.data_seed, o.vln_per_house, o.ndh_per_house, o.threads);
  runStage(stages, "houses", house_args, d.houses, d.houses / "houses.json", addGenHousesCommand, changed);
  runStage(stages, "tasks", task_args, d.tasks, d.tasks / "config.json", addGenTasksCommand, changed);
  agent::VisionTrainConfig vc = demoVision();
  std::tie(vc.net.width, vc.net.height) = parseSize("--view-size", o.view_size);
  if (o.vision_epochs >= 0) vc.epochs = o.vision_epochs;
  vc.seed = o.data_seed, vc.threads = o.threads, vc.torch_threads = o.cnn_threads;
  const agent::FeatureBuildResult f = agent::buildFeatures(d.houses, d.tasks / "graphs", dir / "features", vc);
  std::printf("%s %s\n", f.reused ? "reusing" : "wrote", f.features.c_str());
  d.features = f.features;
  // What a run's results depend on besides its settings: the stages' arguments and the bytes
  // of the task files and features (a changed generator gives other bytes for the same arguments).
  nlohmann::json task_hashes = nlohmann::json::object();
  for (const auto& e : fs::directory_iterator(d.tasks))
    if (e.path().extension() == ".json" && e.path().filename().string().find('_') != std::string::npos)
      task_hashes[e.path().filename().string()] = agent::fileHash(e.path());
  d.fingerprint = {{"houses", house_args},
                   {"tasks", task_args},
                   {"task_files", task_hashes},
                   {"features", agent::fileHash(d.features)}};
  return d;
}

// The settings of one configuration: the demo's training with the experiment's sizes, then the
// configuration's `emnav train` flags, parsed as `emnav train` parses them.
agent::RunSpec runSpec(const ExperimentOptions& o, const SharedData& d, const agent::Configuration& c, int seed) {
  agent::RunSpec base = demoTraining();
  base.houses = d.houses, base.tasks = d.tasks, base.features = d.features;
  base.iterations = o.iterations;
  base.eval_every = std::min(o.eval_every, o.iterations);
  base.checkpoint_every = std::max(1, std::min(100, o.iterations));
  base.progress = false;
  base.train.batch_size = o.batch_size;
  base.train.workers = o.workers;
  base.train.threads = o.torch_threads;
  base.train.seed = std::uint64_t(seed);
  base.train.model.applyPreset(base.train.model.preset);
  base.train.learner.lr_decay_iterations = base.train.learner.lr_final_fraction < 1 ? o.iterations : 0;
  CLI::App app;
  FlagOverrides<agent::RunSpec> flags(app, base);
  std::vector<std::string> reversed(c.flags.rbegin(), c.flags.rend());
  app.parse(reversed);
  agent::RunSpec s = base;
  flags.applyTo(s);
  return s;
}

// The rows of one finished run: best.pt on each split, evaluated once (RUN/eval/<split>_selected).
std::vector<agent::ResultRow> evaluateRunRows(const ExperimentRun& r) {
  std::vector<agent::ResultRow> rows;
  for (const std::string split : {"val_seen", "val_unseen", "test"}) {
    const fs::path out = r.dir / "eval" / (split + "_selected"), metrics = out / "metrics.json";
    std::error_code ec;
    if (!fs::exists(metrics, ec) || fs::last_write_time(metrics) < fs::last_write_time(r.dir / "finished.json"))
      agent::evaluateRun(r.dir, split, "selected", false, {}, out);
    const nlohmann::json m = readJson(metrics);
    for (const auto& [task, e] : m.items()) {
      agent::ResultRow base;
      base.config = r.config, base.run = r.key, base.seed = r.seed, base.split = split, base.task = task;
      base.agent = "agent", base.iteration = e.value("iteration", std::int64_t(-1));
      for (auto& row : agent::resultRows(e.at("metrics"), base)) rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::vector<agent::ResultRow> baselineRows(const SharedData& d) {
  agent::RunSpec spec;
  spec.houses = d.houses, spec.tasks = d.tasks, spec.features = d.features;
  std::vector<agent::ResultRow> rows;
  for (const std::string split : {"val_seen", "val_unseen", "test"})
    for (const auto& [task, by_agent] : agent::evaluateBaselines(spec, split))
      for (const auto& [name, rep] : by_agent) {
        agent::ResultRow base;
        base.split = split, base.task = task, base.agent = name;
        for (auto& row : agent::resultRows(sim::reportToJson(rep, true), base)) rows.push_back(std::move(row));
      }
  return rows;
}

void plot(const fs::path& dir) {
  const fs::path script = fs::path(EMNAV_SOURCE_DIR) / "tools" / "plot_experiment.py";
  std::error_code ec;
  if (!fs::exists("/usr/bin/python3", ec) || !fs::exists(script, ec)) {
    std::fprintf(stderr, "emnav: warning: no plots (needs /usr/bin/python3 and %s); tables written\n", script.c_str());
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "'";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "emnav: warning: %s failed; tables written\n", script.c_str());
}

void runExperiment(const ExperimentOptions& o) {
  reexecForTraining(true);
  const agent::Plan& plan = agent::planNamed(o.plan);
  const std::vector<int> given = o.seeds.empty() ? std::vector<int>{} : parseIntList("--seeds", o.seeds);
  if (std::set<int>(given.begin(), given.end()).size() != given.size())
    throw Error("--seeds", "a seed is given twice: '" + o.seeds + "'");
  std::set<std::string> headline;  // the configurations the protocol gives 5 seeds
  for (const char* p : {"table1", "env"})
    for (const auto& c : agent::planNamed(p).configurations) headline.insert(c);
  auto seedsOf = [&](const std::string& config) {
    if (!given.empty()) return given;
    return headline.count(config) ? std::vector<int>{1, 2, 3, 4, 5} : std::vector<int>{1, 2, 3};
  };
  const fs::path dir = fs::absolute(o.out).lexically_normal();
  if (fs::exists(dir) && !fs::is_directory(dir)) throw Error(o.out, "exists and is not a folder");
  const auto t0 = Clock::now();

  std::printf("== 1/4 shared data: %d train, %d val_unseen, %d test houses\n", o.houses.train, o.houses.val_unseen,
              o.houses.test);
  std::fflush(stdout);
  const SharedData data = makeData(o, dir / "data");

  std::vector<ExperimentRun> runs;
  std::set<std::string> keys;
  for (const auto& name : plan.configurations) {
    const agent::Configuration& c = agent::configurationNamed(name);
    for (int seed : seedsOf(c.name)) {
      ExperimentRun r;
      r.config = c.name, r.seed = seed, r.data = data.fingerprint;
      r.key = agent::configurationKey(c.flags) + "-seed" + std::to_string(seed);
      if (!keys.insert(r.key).second) continue;  // same settings as a configuration already listed
      r.dir = dir / "runs" / r.key;
      r.spec = runSpec(o, data, c, seed);
      runs.push_back(std::move(r));
    }
  }
  std::printf("\n== 2/4 training: %zu runs (%zu configurations, %s seeds), %d at a time\n", runs.size(),
              plan.configurations.size(), o.seeds.empty() ? "the protocol's" : o.seeds.c_str(), o.jobs);
  std::fflush(stdout);
  const auto finished = trainRuns(runs, o.jobs, o.stop_after);

  std::printf("\n== 3/4 evaluating best.pt of %zu finished runs on val_seen, val_unseen, test\n", finished.size());
  std::fflush(stdout);
  std::vector<agent::ResultRow> rows = baselineRows(data);
  for (const auto* r : finished) {
    auto more = evaluateRunRows(*r);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  writeFileAtomic(dir / "results.csv", agent::resultsToCsv(rows));

  std::printf("\n== 4/4 tables and plots\n");
  // The tables come from the file just written, so that they are what results.csv says.
  const auto read = agent::resultsFromCsv(readFile(dir / "results.csv"), (dir / "results.csv").string());
  writeFileAtomic(dir / "tables.md", agent::experimentTables(read, plan, {(dir / "results.csv").string()}));
  plot(dir);
  writeConfig(dir, "experiment",
              {{"plan", o.plan},
               {"seeds", o.seeds.empty() ? nlohmann::json("protocol: 1-5 for table1 and env, 1-3 others")
                                         : nlohmann::json(given)},
               {"jobs", o.jobs},
               {"train_houses", o.houses.train},
               {"val_houses", o.houses.val_unseen},
               {"test_houses", o.houses.test},
               {"data_seed", o.data_seed},
               {"vln_per_house", o.vln_per_house},
               {"ndh_per_house", o.ndh_per_house},
               {"view_size", o.view_size},
               {"vision_epochs", o.vision_epochs},
               {"iterations", o.iterations},
               {"eval_every", o.eval_every},
               {"batch_size", o.batch_size},
               {"workers", o.workers},
               {"torch_threads", o.torch_threads},
               {"cnn_threads", o.cnn_threads},
               {"stop_after_iterations", o.stop_after}});
  std::printf("%zu of %zu runs finished%s; %.0f s\nwrote %s\n      %s\n", finished.size(), runs.size(),
              finished.size() < runs.size() ? " (rerun to continue the others)" : "", secondsSince(t0),
              (dir / "results.csv").c_str(), (dir / "tables.md").c_str());
}

// --update-doc: the document's marked sections recomputed from a results file.
void updateDoc(const ExperimentOptions& o) {
  const auto rows = agent::resultsFromCsv(readFile(o.results), o.results);
  const std::string before = readFile(o.update_doc);
  const std::string after = agent::renderMarkedTables(before, rows, o.update_doc, o.results);
  if (o.check) {
    if (after != before)
      throw Error(o.update_doc, "its tables are not what " + o.results + " gives (run `emnav experiment --update-doc " +
                                    o.update_doc + " --results " + o.results + "`)");
    std::printf("%s: its tables are what %s gives\n", o.update_doc.c_str(), o.results.c_str());
    return;
  }
  writeFileAtomic(o.update_doc, after);
  std::printf("rewrote the tables of %s from %s\n", o.update_doc.c_str(), o.results.c_str());
}

}  // namespace

void addExperimentCommand(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  std::string plans;
  for (const auto& p : agent::plans()) plans += "\n  " + p.name + ": " + p.about;
  CLI::App* c = app.add_subcommand(
      "experiment",
      "Run one of the paper's experiment plans: shared houses, tasks and features; each configuration x seed "
      "trained in its own folder (finished runs skipped, interrupted ones resumed); best.pt of each run on "
      "val_seen, val_unseen and test; DIR/results.csv, DIR/tables.md (mean ± std over seeds, the paper's "
      "figures beside, claims with intervals over seeds and houses) and DIR/plots; --update-doc FILE --results CSV "
      "regenerates a document's marked tables from a results file. Plans:" +
          plans);
  c->add_option("--plan", o->plan, "experiment plan")->check(CLI::IsMember(agent::planNames()));
  c->add_option("--out", o->out, "output folder (shared data, runs, results)");
  c->add_option("--seeds", o->seeds,
                "training seeds, comma-separated (default: the protocol's, 1-5 for the table1 and env "
                "configurations and 1-3 for the others)");
  c->add_option("--jobs", o->jobs, "runs trained at the same time (each uses --workers threads)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--train-houses", o->houses.train, "generated train houses")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  c->add_option("--val-houses", o->houses.val_unseen, "generated val_unseen houses (checkpoint selection)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  c->add_option("--test-houses", o->houses.test, "generated test houses (the headline figures)")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  c->add_option("--generator", o->houses.generator,
                "floor plans: homes (the default: laid out like real homes, 1-3 storeys) or classic (the experiments "
                "before the homes generator)")
      ->check(CLI::IsMember(scenes::floorPlanGenerators()))
      ->capture_default_str();
  c->add_option("--furniture", o->houses.furniture,
                "procedural or catalog (models people made: `emnav gen-houses --furniture`)")
      ->check(CLI::IsMember({"procedural", "catalog"}))
      ->capture_default_str();
  c->add_option("--walls", o->houses.walls, "wall paints: saturated, homes or textured (`emnav gen-houses --walls`)")
      ->check(CLI::IsMember(scenes::wallPaletteNames()))
      ->capture_default_str();
  c->add_option("--light", o->houses.light, "flat or homes (windows and lamps, baked: `emnav gen-houses --light`)")
      ->check(CLI::IsMember(scenes::lightNames()))
      ->capture_default_str();
  c->add_option("--data-seed", o->data_seed, "seed of houses, tasks and the view CNN")->capture_default_str();
  c->add_option("--vln-per-house", o->vln_per_house, "VLN paths per house")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--ndh-per-house", o->ndh_per_house, "NDH dialogs per house")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--view-size", o->view_size, "size of each of the 36 rendered views (WxH)")->capture_default_str();
  c->add_option("--vision-epochs", o->vision_epochs, "view CNN pre-training epochs (-1: the features default)")
      ->capture_default_str();
  c->add_option("--iterations", o->iterations, "training iterations per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--eval-every", o->eval_every, "val_unseen evaluation (checkpoint selection) every N iterations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--batch-size", o->batch_size, "episodes per iteration")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--workers", o->workers, "data-parallel worker threads per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--threads", o->threads, "rendering threads")->capture_default_str()->check(CLI::PositiveNumber);
  c->add_option("--torch-threads", o->torch_threads, "LibTorch threads of agent training")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--cnn-threads", o->cnn_threads, "LibTorch threads of the view CNN (pre-training, features)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--stop-after-iterations", o->stop_after,
                "train each run to at most this iteration in this invocation, leaving it to resume (a plan over "
                "several invocations; 0 = no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  auto* doc = c->add_option("--update-doc", o->update_doc,
                            "instead of running: rewrite FILE's sections between '<!-- begin tables:PLAN -->' and "
                            "'<!-- end tables:PLAN -->' with PLAN's tables computed from --results");
  auto* results = c->add_option("--results", o->results, "--update-doc: the results.csv the tables come from");
  c->add_flag("--check", o->check, "--update-doc: change nothing; exit 1 when FILE is not what the results give");
  doc->needs(results);
  results->needs(doc);
  c->callback([o] {
    if (!o->update_doc.empty()) return updateDoc(*o);
    if (o->plan.empty() || o->out.empty()) throw CLI::RequiredError("--plan and --out (or --update-doc)");
    runExperiment(*o);
  });
}

}  // namespace emnav::tools
