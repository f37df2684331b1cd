#include "agent/training_run.h"

#include "agent/async_training.h"
#include "agent/best_checkpoints.h"
#include "agent/graph_environment.h"
#include "agent/process_group.h"
#include "agent/run_dir.h"
#include "agent/runtime.h"
#include "agent/selected_checkpoint.h"
#include "agent/task_episodes.h"
#include "agent/trainer.h"
#include "agent/training_pool.h"
#include "agent/vision_features.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "sim/episodes/task_house_io.h"
#include "sim/eval/baseline.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"
#include "sim/tasks/task_predictions.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>

namespace fs = std::filesystem;

namespace emnav::agent {

// ---------------------------------------------------------------------------------------------
// What a run reads

namespace {

fs::path taskFilePath(const fs::path& dir, Task t, const std::string& split) {
  return dir / ((t == Task::kVln ? "R2R_" : "NDH_") + split + ".json");
}

}  // namespace

RunSpec readRunSpec(const fs::path& run_dir) {
  const fs::path config_file = RunDir(run_dir).configFile();
  std::error_code ec;
  if (!fs::is_regular_file(config_file, ec)) throw Error(config_file.string(), "not a training run (no config.json)");
  return runSpecFromJson(readJson(config_file), config_file.string());
}

fs::path runTaskFile(const RunSpec& spec, const std::string& task, const std::string& split) {
  return taskFilePath(spec.tasks, parseTask(task), split);
}

std::map<std::string, std::map<std::string, sim::EvalReport>> evaluateBaselines(const RunSpec& spec,
                                                                                const std::string& split,
                                                                                std::uint64_t seed) {
  std::map<std::string, std::map<std::string, sim::EvalReport>> out;
  for (const auto& task : spec.task_names) {
    const fs::path file = runTaskFile(spec, task, split);
    const sim::TaskFile tf = sim::loadTaskFile(file, sim::NdhPath::kPlanner);
    std::set<std::string> scans;
    for (const auto& t : tf.tasks) scans.insert(t.scan);
    const auto loaded = sim::loadGraphs(spec.tasks / "graphs", {scans.begin(), scans.end()});
    const sim::GraphMap graphs(loaded.begin(), loaded.end());
    sim::BaselineConfig bc;
    bc.seed = seed;
    for (auto b : {sim::Baseline::kRandom, sim::Baseline::kShortest}) {
      auto rep = sim::evaluatePredictions(tf.tasks, graphs, sim::runBaseline(b, tf.tasks, graphs, bc),
                                          std::string("baseline ") + sim::baselineName(b));
      rep.split = split;
      out[task][sim::baselineName(b)] = std::move(rep);
    }
  }
  return out;
}

namespace {

// One task file's tasks, stored at [offset, offset + tasks.size()) of the run's GraphTaskSet.
struct Slice {
  Task task = Task::kVln;
  std::string split;
  fs::path file;
  std::vector<sim::Task> tasks;
  std::int64_t offset = 0;
  std::vector<Episode> episodes;
};

// The viewpoints each episode visits (what the leaderboard format needs), filled while
// `enabled` by the environments the Trainer makes, from one thread per worker.
struct Recorder {
  bool enabled = false;
  std::mutex mutex;
  std::map<std::int64_t, std::vector<sim::TrajectoryStep>> paths;  // by Episode::key
};

class RecordingEnvironment : public Environment {
 public:
  RecordingEnvironment(std::shared_ptr<const GraphTaskSet> set, std::shared_ptr<Recorder> rec)
      : env_(std::move(set)), rec_(std::move(rec)) {}
  Observation reset(const Episode& e) override {
    Observation o = env_.reset(e);
    key_ = e.key;
    if (rec_->enabled) {
      std::lock_guard lock(rec_->mutex);
      rec_->paths[key_] = {{o.viewpoint, double(o.heading), double(o.elevation)}};
    }
    return o;
  }
  StepResult step(int action) override {
    StepResult r = env_.step(action);
    if (rec_->enabled && !r.done) {
      std::lock_guard lock(rec_->mutex);
      rec_->paths[key_].push_back(
          {r.observation.viewpoint, double(r.observation.heading), double(r.observation.elevation)});
    }
    return r;
  }

 private:
  GraphEnvironment env_;
  std::shared_ptr<Recorder> rec_;
  std::int64_t key_ = 0;
};

struct RunWorld {
  std::vector<std::string> train_houses;
  std::map<std::string, int> house_ids;
  std::vector<Slice> train;  // one per task of the run (train split)
  std::vector<Slice> eval;   // split x task
  std::shared_ptr<GraphTaskSet> set = std::make_shared<GraphTaskSet>();
  sim::GraphMap graphs;
  std::shared_ptr<Recorder> recorder = std::make_shared<Recorder>();

  Trainer::EnvFactory factory() const {
    std::shared_ptr<const GraphTaskSet> s = set;
    auto r = recorder;
    return [s, r] { return std::make_unique<RecordingEnvironment>(s, r); };
  }
};

std::vector<Task> runTasks(const RunSpec& spec) {
  std::vector<Task> out;
  for (const auto& t : spec.task_names) out.push_back(parseTask(t));
  return out;
}

TextOptions textOptions(const RunSpec& spec) {
  return {parseNdhInputs(spec.ndh_inputs), spec.max_tokens, spec.ndh_newest_first};
}

// Loads houses, task files, graphs and features and checks them against each other; writes
// nothing. Train NDH uses spec.ndh_supervision's paths, evaluation the planner's.
RunWorld loadWorld(const RunSpec& spec, bool with_train, const std::vector<std::string>& eval_splits,
                   const std::vector<fs::path>& task_files = {}) {
  RunWorld w;
  for (const auto& h : sim::listHouses(spec.houses))
    if (h.split == "train") w.train_houses.push_back(h.scan);
  if (w.train_houses.empty())
    throw Error((spec.houses / "houses.json").string(),
                "no house in split 'train' (the environment classifier's labels)");
  for (std::size_t i = 0; i < w.train_houses.size(); ++i) w.house_ids[w.train_houses[i]] = int(i);

  auto load = [&](Task t, const std::string& split, sim::NdhPath ref) {
    Slice s;
    s.task = t, s.split = split, s.file = taskFilePath(spec.tasks, t, split);
    std::error_code ec;
    if (!fs::is_regular_file(s.file, ec))
      throw Error(s.file.string(),
                  "missing task file (written by `emnav gen-tasks --out " + spec.tasks.string() + "`)");
    sim::TaskFile tf = sim::loadTaskFile(s.file, ref);
    if ((tf.kind == sim::TaskKind::kVLN) != (t == Task::kVln))
      throw Error(s.file.string(), std::string("expected ") + (t == Task::kVln ? "R2R" : "NDH") + " entries");
    s.tasks = std::move(tf.tasks);
    return std::make_pair(std::move(s), std::move(tf));
  };
  std::vector<sim::TaskFile> files;
  for (Task t : runTasks(spec)) {
    if (with_train) {
      auto [s, tf] = load(t, "train", sim::NdhPath::kTrusted);
      if (s.tasks.empty()) throw Error(s.file.string(), "no training episodes");
      w.train.push_back(std::move(s));
      files.push_back(std::move(tf));
    }
    for (const auto& split : eval_splits) {
      auto [s, tf] = load(t, split, sim::NdhPath::kPlanner);
      w.eval.push_back(std::move(s));
      files.push_back(std::move(tf));
    }
  }

  // Any other task file (rollouts): its kind decides the task, its stem names the split.
  for (const auto& file : task_files) {
    Slice s;
    s.file = file, s.split = file.stem().string();
    sim::TaskFile tf = sim::loadTaskFile(file, sim::NdhPath::kPlanner);
    s.task = tf.kind == sim::TaskKind::kVLN ? Task::kVln : Task::kNdh;
    s.tasks = std::move(tf.tasks);
    w.eval.push_back(std::move(s));
    files.push_back(std::move(tf));
  }

  std::set<std::string> scans;
  for (const auto* group : {&w.train, &w.eval})
    for (const auto& s : *group)
      for (const auto& t : s.tasks) scans.insert(t.scan);
  const auto loaded = sim::loadGraphs(spec.tasks / "graphs", {scans.begin(), scans.end()});
  w.graphs = sim::GraphMap(loaded.begin(), loaded.end());
  // Player paths may skip nodes (CVDN records them with gaps): only R2R paths must be walks.
  for (const auto& f : files) sim::validateTaskFile(f, w.graphs, f.kind == sim::TaskKind::kVLN);
  if (spec.ndh_supervision == "goal")
    for (auto& s : w.train)
      if (s.task == Task::kNdh) sim::useGoalRoomPaths(s.tasks, w.graphs);

  auto features = FeatureFile::open(spec.features);
  for (const auto& scan : scans) {
    const auto& g = *w.graphs.at(scan);
    for (int i = 0; i < g.size(); ++i)
      if (!features->find(scan, g.node(i).id))
        throw Error(spec.features.string(), "no features for viewpoint '" + g.node(i).id + "' of scan '" + scan +
                                                "' (" + std::to_string(features->size()) + " viewpoints in the file)");
  }
  if (spec.finetune_vision) {
    auto images = ViewImages::open(spec.view_images);
    std::set<std::pair<std::string, std::string>> have(images->index().begin(), images->index().end());
    for (const auto& scan : scans) {
      const auto& g = *w.graphs.at(scan);
      for (int i = 0; i < g.size(); ++i)
        if (!have.count({scan, g.node(i).id}))
          throw Error(spec.view_images.string(), "no images for viewpoint '" + g.node(i).id + "' of scan '" + scan +
                                                     "' (`emnav features --save-images` writes them)");
    }
    w.set->images = images;
  }
  w.set->graphs = w.graphs;
  w.set->features = features;
  w.set->ndh_reward_location = spec.ndh_reward == "location";
  for (auto* group : {&w.train, &w.eval})
    for (auto& s : *group) {
      s.offset = std::int64_t(w.set->tasks.size());
      w.set->tasks.insert(w.set->tasks.end(), s.tasks.begin(), s.tasks.end());
    }
  return w;
}

// Greedy decoding of one slice with the trainer's current parameters.
struct Decoded {
  sim::EvalReport report;
  std::vector<sim::Prediction> predictions;
  std::vector<std::vector<sim::ActionProbabilities>> probabilities;  // per prediction, per step; if asked
};

// The greedy policy's distribution at each step, keyed by where each move leads.
std::vector<sim::ActionProbabilities> stepProbabilities(const Trajectory& t) {
  std::vector<sim::ActionProbabilities> out;
  for (const TrajectoryStep& s : t.steps) {
    const Observation& o = s.observation;
    if (s.probabilities.size() != std::size_t(o.num_candidates) ||
        o.candidate_viewpoints.size() != std::size_t(o.num_candidates))
      break;
    sim::ActionProbabilities p;
    p.stop = s.probabilities[0];
    for (std::size_t k = 1; k < s.probabilities.size(); ++k) p.moves[o.candidate_viewpoints[k]] = s.probabilities[k];
    out.push_back(std::move(p));
  }
  return out;
}

// `with_probabilities`: also keep the policy's distribution at every step (rollout logs; the
// evaluations during training do not need it).
Decoded decode(Trainer& trainer, RunWorld& w, const Slice& s, const std::string& label,
               bool with_probabilities = false) {
  Decoded d;
  if (s.episodes.empty()) {
    d.report.split = s.split;
    d.report.kind = s.task == Task::kVln ? sim::TaskKind::kVLN : sim::TaskKind::kNDH;
    return d;
  }
  w.recorder->enabled = true;
  w.recorder->paths.clear();
  const std::vector<Trajectory> trajectories = trainer.rollout(s.episodes, ActMode::kGreedy);
  w.recorder->enabled = false;
  for (std::size_t i = 0; i < s.tasks.size(); ++i) {
    d.predictions.push_back({s.tasks[i].id, w.recorder->paths.at(s.offset + std::int64_t(i))});
    if (with_probabilities) d.probabilities.push_back(stepProbabilities(trajectories.at(i)));
  }
  w.recorder->paths.clear();
  d.report = sim::evaluatePredictions(s.tasks, w.graphs, d.predictions, label);
  d.report.split = s.split;
  return d;
}

sim::TaskKind kindOf(Task t) { return t == Task::kVln ? sim::TaskKind::kVLN : sim::TaskKind::kNDH; }

fs::path absolutePath(const fs::path& p) { return p.empty() ? p : fs::absolute(p).lexically_normal(); }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The spec as the run stores it: checked, with absolute paths.
RunSpec checkedSpec(const RunSpec& in) {
  validateRunSpec(in, "run spec");
  RunSpec spec = in;
  spec.houses = absolutePath(spec.houses), spec.tasks = absolutePath(spec.tasks),
  spec.features = absolutePath(spec.features);
  spec.vision_model = absolutePath(spec.vision_model), spec.view_images = absolutePath(spec.view_images);
  return spec;
}

// agent/README.md "Fine-tuning the CNN with the policy": the model loads the CNN from
// vision_model, the environment adds the views' images.
void useFinetunedVision(RunSpec& spec) {
  std::error_code ec;
  if (!fs::is_regular_file(spec.vision_model, ec))
    throw Error(spec.vision_model.string(), "--vision: no such CNN file (`emnav features` OUT/vision.pt)");
  spec.train.model.finetune_vision = true;
  spec.train.model.vision_model = spec.vision_model.string();
}

// The run's vocabulary: per task the tokens of its train texts, as the agent reads them.
Vocabulary runVocabulary(const RunWorld& w, const RunSpec& spec) {
  const TextOptions text = textOptions(spec);
  std::vector<std::vector<std::string>> texts[kNumTasks];
  for (const auto& s : w.train)
    for (const auto& t : s.tasks) texts[int(s.task)].push_back(taskTokens(t, text));
  return buildRunVocabulary(texts[0], texts[1], spec.vocab_min_count);
}

// Train episodes carry their house's label; evaluation episodes label unknown houses 0.
void makeRunEpisodes(RunWorld& w, const Vocabulary& vocab, const RunSpec& spec) {
  const TextOptions text = textOptions(spec);
  for (auto& s : w.train) s.episodes = makeEpisodes(s.tasks, s.offset, vocab, w.house_ids, text);
  for (auto& s : w.eval) s.episodes = makeEpisodes(s.tasks, s.offset, vocab, w.house_ids, text, 0);
}

std::vector<TrainEpisodes> trainEpisodes(const RunWorld& w) {
  std::vector<TrainEpisodes> out;
  for (const auto& s : w.train) out.push_back({s.task, s.file.string(), &s.episodes});
  return out;
}

nlohmann::json runInfo(const BlasInfo& blas, const RunWorld& w, const Vocabulary& vocab, const Trainer& trainer,
                       const std::vector<Episode>& pool) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& s : w.train) counts[taskName(s.task)]["train"] = s.episodes.size();
  for (const auto& s : w.eval) counts[taskName(s.task)][s.split] = s.episodes.size();
  return {{"blas", blas.library},
          {"blas_kind", blas.kind},
          {"blas_gflops", blas.gflops},
          {"threads", blas.threads},
          {"glibc_tunables", glibcTunables()},
          {"train_houses", w.train_houses},
          {"vocab_size", vocab.size()},
          {"parameters", trainer.numParameters()},
          {"training_pool", poolCounts(pool)},
          {"episodes", counts}};
}

// What a training run holds while it trains.
struct Training {
  RunWorld& world;
  RunDir& dir;
  Trainer& trainer;
  BestCheckpoints& best;
  SelectedCheckpoint& selected;
  RunSummary& summary;
  bool writer = true;                       // false: a follower process of a job (writes and evaluates nothing)
  std::function<IterationStats()> iterate;  // the trainer's, or the asynchronous learner's
};

// Greedy decoding of every eval slice at iteration `it`: predictions, metrics.jsonl lines and
// the best checkpoints.
void evaluateAt(Training& t, std::int64_t it) {
  std::vector<nlohmann::json> lines;
  std::map<std::string, nlohmann::json> on_selection_split;  // task -> metrics
  for (const auto& s : t.world.eval) {
    const std::string task = taskName(s.task);
    const fs::path pred_file = t.dir.predictionFile(s.split, task, it);
    Decoded d = decode(t.trainer, t.world, s, pred_file.string());
    sim::writePredictions(pred_file, d.predictions, kindOf(s.task));
    nlohmann::json m = sim::reportToJson(d.report, false);
    lines.push_back(
        {{"iteration", it}, {"split", s.split}, {"task", task}, {"metrics", m}, {"predictions", pred_file.string()}});
    t.summary.last_metrics[s.split][task] = m;
    t.best.consider(s.split, s.task, m, [&](const fs::path& f) { t.trainer.save(f); });
    if (s.split == t.best.split()) on_selection_split[task] = m;
  }
  t.selected.consider(t.best.split(), it, on_selection_split, [&](const fs::path& f) { t.trainer.save(f); });
  t.dir.appendMetrics(lines);
}

nlohmann::json trainLine(const IterationStats& s, double secs, double eps) {
  return {{"iteration", s.iteration},
          {"loss", s.loss},
          {"bc_loss", s.bc_loss},
          {"sampled_bc_loss", s.sampled_bc_loss},
          {"pg_loss", s.pg_loss},
          {"value_loss", s.value_loss},
          {"env_loss", s.env_loss},
          {"env_accuracy", s.env_accuracy},
          {"entropy", s.entropy},
          {"mean_reward", s.mean_reward},
          {"episodes", s.episodes},
          {"steps", s.steps},
          {"ms_per_iteration", 1000 * secs},
          {"actor_ms", 1000 * s.actor_seconds},
          {"learner_ms", 1000 * s.learner_seconds},
          {"mean_rho", s.mean_rho},
          {"policy_lag", s.policy_lag},
          {"actor_wait_ms", 1000 * s.actor_wait_seconds},
          {"actor_act_ms", 1000 * s.actor_act_seconds},
          {"episodes_per_second", eps}};
}

// The progress bar's status: smoothed loss, speed and the last evaluation on the selection split.
std::string statusLine(const Training& t, double loss, double eps) {
  const std::string& split = t.best.split();
  std::string st = "loss " + fmt("%.3f", loss) + ", " + fmt("%.1f", eps) + " ep/s";
  if (t.summary.last_metrics.contains(split))
    for (const auto& [task, m] : t.summary.last_metrics[split].items())
      st += task == "vln" ? ", " + split + " SPL " + fmt("%.2f", m.value("spl", 0.0))
                          : ", " + split + " progress " + fmt("%.2f", m.value("progress", 0.0));
  return st;
}

// Iterations up to spec.iterations, logging every log_every, evaluating every eval_every and
// writing last.pt every checkpoint_every (all three at the last iteration too).
void trainIterations(Training& t, const RunSpec& spec) {
  const std::int64_t first = t.trainer.iteration();
  Progress bar("train", std::size_t(std::max<std::int64_t>(0, spec.iterations - first)), spec.progress && t.writer);
  double loss_avg = NAN;
  std::int64_t it = first;
  while (it < spec.iterations) {
    const auto t0 = std::chrono::steady_clock::now();
    const IterationStats s = t.iterate();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    it = s.iteration;
    loss_avg = std::isnan(loss_avg) ? s.loss : 0.9 * loss_avg + 0.1 * s.loss;
    const double eps = s.episodes / std::max(secs, 1e-9);
    if (t.writer && spec.log_every > 0 && (it % spec.log_every == 0 || it == spec.iterations))
      t.dir.appendTrain(trainLine(s, secs, eps));
    const bool evaluate =
        spec.eval_every > 0 && !t.world.eval.empty() && (it % spec.eval_every == 0 || it == spec.iterations);
    const bool checkpoint = (spec.checkpoint_every > 0 && it % spec.checkpoint_every == 0) || it == spec.iterations;
    if (evaluate || checkpoint) t.trainer.shareState();  // every process: the saves' actor RNG states
    if (t.writer && evaluate) evaluateAt(t, it);
    // After the evaluation, so that a resumed run knows the best checkpoints up to here.
    if (checkpoint) t.trainer.save(t.dir.lastCheckpoint());
    bar.setStatus(statusLine(t, loss_avg, eps));
    bar.tick();
  }
  bar.finish();
}

// The one-checkpoint criterion (selected_checkpoint.h): NDH progress is normalised by the
// shortest agent's on the selection split's episodes, scored as evaluateBaselines scores it.
SelectionCriterion selectionCriterion(const RunSpec& spec, const std::string& split) {
  SelectionCriterion c;
  c.tasks = spec.task_names;
  if (!split.empty() && std::find(c.tasks.begin(), c.tasks.end(), "ndh") != c.tasks.end()) {
    RunSpec ndh = spec;
    ndh.task_names = {"ndh"};
    c.shortest_ndh_progress = evaluateBaselines(ndh, split).at("ndh").at("shortest").mean.progress;
  }
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// trainRun

RunSummary trainRun(const RunSpec& spec_in, const fs::path& run_dir, bool resume, const DistributedJob* job) {
  const auto t_start = std::chrono::steady_clock::now();
  RunSpec spec = checkedSpec(spec_in);
  const bool async = job && job->mode == JobMode::kAsync;
  const bool writer = !job || job->env.rank == 0;
  const int workers = !job ? spec.train.workers : async ? job->env.world_size - 1 : job->env.world_size;
  if (async && workers < 1)
    throw Error("training job", "--distributed async needs a learner and at least one actor (WORLD_SIZE >= 2)");
  if (async && spec.finetune_vision)
    throw Error("training job", "--distributed async does not fine-tune the CNN (--finetune-vision): use sync");
  if (job && spec.train.workers != workers)
    throw Error("run spec", "workers (" + std::to_string(spec.train.workers) + ") must equal " +
                                (async ? "the job's actors, WORLD_SIZE - 1 (" : "WORLD_SIZE (") +
                                std::to_string(workers) + ") in a distributed run");
  // The learner corrects for its actors' lag.
  if (async) spec.train.learner.vtrace = true;
  RunDir dir(run_dir);
  if (writer) dir.checkStart(resume);
  if (spec.finetune_vision) useFinetunedVision(spec);

  // Everything is read and checked before anything is written.
  RunWorld w = loadWorld(spec, true, spec.eval_splits);
  const Vocabulary vocab = runVocabulary(w, spec);
  spec.train.model.vocab_size = vocab.size();
  spec.train.model.feature_dim = w.set->featureDim();
  spec.train.model.num_houses = int(w.train_houses.size());
  makeRunEpisodes(w, vocab, spec);
  const std::vector<Episode> pool = trainingPool(trainEpisodes(w), spec);
  if (resume) dir.checkResumable(spec, vocab);

  // After the input checks, so that a bad input gives one line (the BLAS check may warn).
  const BlasInfo blas = configureTorch(spec.train.threads);
  tuneAllocator(AllocatorTuning::kKeepHeap);
  const std::chrono::seconds timeout{job ? job->timeout_seconds : 0};
  std::shared_ptr<ProcessGroup> group = job && !async ? std::make_shared<ProcessGroup>(job->env, timeout) : nullptr;
  Trainer trainer(spec.train, pool, w.factory(), group);
  if (async && !writer) {  // an actor: acts until the learner has finished, writes nothing
    trainer.restrictToWorker(job->env.rank - 1);
    runActor(job->env, job->async, trainer, timeout);
    return {};
  }
  std::int64_t resumed_from = -1;
  std::error_code ec;
  if (resume) {
    if (fs::is_regular_file(dir.lastCheckpoint(), ec)) trainer.load(dir.lastCheckpoint());
    if (writer) dir.keepLogsUpTo(trainer.iteration());
    resumed_from = trainer.iteration();
  }
  // Decided before any process can write last.pt, so that all make the same (collective) save.
  const bool had_last = fs::is_regular_file(dir.lastCheckpoint(), ec);
  if (writer) dir.write(spec, vocab, runInfo(blas, w, vocab, trainer, pool));

  BestCheckpoints best(spec.eval_splits, dir);
  SelectedCheckpoint selected(writer ? selectionCriterion(spec, best.split()) : SelectionCriterion{}, best.split(),
                              dir);
  RunSummary summary;
  summary.resumed_from = resumed_from;
  if (writer) {
    best.restore(dir.metricsLog());
    selected.restore(dir.metricsLog());
    for (const auto& l : dir.metricsLog())  // the status line shows a resumed run's evaluations so far
      if (l.value("split", "") == best.split())
        summary.last_metrics[best.split()][l.value("task", "")] = l.at("metrics");
  }
  std::unique_ptr<AsyncLearner> learner =
      async ? std::make_unique<AsyncLearner>(job->env, job->async, trainer, w.factory(), timeout) : nullptr;
  Training t{w,        dir,     trainer, best,
             selected, summary, writer,  [&] { return learner ? learner->iterate() : trainer.iterate(); }};
  const std::int64_t first = trainer.iteration();
  trainIterations(t, spec);
  if (learner) learner->finish();
  if (trainer.iteration() == first && !had_last) {  // no iteration ran: the initial parameters
    trainer.shareState();
    trainer.save(dir.lastCheckpoint());
  }
  summary.best = best.files();
  if (selected.iteration() >= 0 && fs::exists(dir.selectedCheckpoint(), ec))
    summary.selected = dir.selectedCheckpoint(), summary.selected_iteration = selected.iteration();
  summary.iterations = trainer.iteration();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return summary;
}

// ---------------------------------------------------------------------------------------------
// evaluateRun

namespace {

// A finished (or running) run opened for decoding: its spec, vocabulary and world.
struct OpenedRun {
  RunSpec spec;
  RunWorld world;
  std::vector<Episode> pool;
};

// Features of other houses must come from the CNN the run's own features came from, or the
// policy reads vectors it never saw. Checked when both sides say which CNN (by hash).
void checkSameVision(const fs::path& run_features, const fs::path& features) {
  const nlohmann::json extra = FeatureFile::open(features)->extra();
  if (!extra.contains("vision") || !extra["vision"].contains("fnv1a64")) return;
  const fs::path own = run_features.parent_path() / "vision.pt";
  std::error_code ec;
  if (!fs::is_regular_file(own, ec)) return;
  if (extra["vision"]["fnv1a64"] != fileHash(own))
    throw Error(features.string(), "features of CNN " + extra["vision"].value("file", std::string("?")) +
                                       ", not of the run's own " + own.string() + " (`emnav features --vision " +
                                       own.string() + "`)");
}

}  // namespace

RunSpec evaluationSpec(const fs::path& run_dir, const EvalInputs& in) {
  RunSpec spec = readRunSpec(run_dir);
  if (!in.tasks.empty()) spec.tasks = fs::absolute(in.tasks).lexically_normal();
  if (!in.features.empty()) {
    const fs::path features = fs::absolute(in.features).lexically_normal();
    checkSameVision(spec.features, features);
    spec.features = features;
  }
  return spec;
}

namespace {

OpenedRun openRun(const fs::path& run_dir, const std::vector<std::string>& splits,
                  const std::vector<fs::path>& task_files, const EvalInputs& inputs = {}) {
  OpenedRun r;
  r.spec = evaluationSpec(run_dir, inputs);
  const RunSpec& spec = r.spec;
  const fs::path vocab_file = RunDir(run_dir).vocabFile();
  const Vocabulary vocab = Vocabulary::fromJson(readJson(vocab_file), vocab_file.string());
  if (vocab.size() != spec.train.model.vocab_size)
    throw Error(vocab_file.string(), "has " + std::to_string(vocab.size()) + " tokens but the model was built for " +
                                         std::to_string(spec.train.model.vocab_size));
  configureTorch(spec.train.threads, false);
  tuneAllocator(AllocatorTuning::kKeepHeap);

  r.world = loadWorld(spec, false, splits, task_files);
  RunWorld& w = r.world;
  if (int(w.train_houses.size()) != spec.train.model.num_houses)
    throw Error((spec.houses / "houses.json").string(), "lists " + std::to_string(w.train_houses.size()) +
                                                            " train houses but the run was trained on " +
                                                            std::to_string(spec.train.model.num_houses));
  if (w.set->featureDim() != spec.train.model.feature_dim)
    throw Error(spec.features.string(), "features have " + std::to_string(w.set->featureDim() - 4) +
                                            " dimensions but the run was trained on " +
                                            std::to_string(spec.train.model.feature_dim - 4));
  const TextOptions text = textOptions(spec);
  for (auto& s : w.eval) {
    s.episodes = makeEpisodes(s.tasks, s.offset, vocab, w.house_ids, text, 0);
    r.pool.insert(r.pool.end(), s.episodes.begin(), s.episodes.end());
  }
  return r;
}

// "best" = best_<task>.pt, "selected" = best.pt, the one checkpoint of every task (last.pt
// when no evaluation ran during training), "last", or a file.
fs::path resolveCheckpoint(const fs::path& run_dir, const std::string& checkpoint, Task task) {
  std::error_code ec;
  const RunDir dir(run_dir);
  fs::path f;
  if (checkpoint == "best") {
    f = dir.bestCheckpoint(taskName(task));
    if (!fs::exists(f, ec)) f = dir.lastCheckpoint();
  } else if (checkpoint == "selected") {
    f = dir.selectedCheckpoint();
    if (!fs::exists(f, ec)) f = dir.lastCheckpoint();
  } else if (checkpoint == "last") {
    f = dir.lastCheckpoint();
  } else {
    f = checkpoint;
  }
  if (!fs::is_regular_file(f, ec)) throw Error(f.string(), "no such checkpoint");
  return f;
}

}  // namespace

RunEvaluation evaluateRun(const fs::path& run_dir, const std::string& split, const std::string& checkpoint,
                          bool progress, const EvalInputs& inputs, const fs::path& out_dir) {
  OpenedRun r = openRun(run_dir, {split}, {}, inputs);
  RunWorld& w = r.world;
  if (r.pool.empty()) throw Error(run_dir.string(), "split '" + split + "' has no episodes");
  // Checkpoint per task, checked before anything runs.
  std::map<std::string, fs::path> files;
  for (const auto& s : w.eval) files[taskName(s.task)] = resolveCheckpoint(run_dir, checkpoint, s.task);
  const std::string name = checkpoint == "best" || checkpoint == "selected" || checkpoint == "last"
                               ? checkpoint
                               : fs::path(checkpoint).stem().string();

  Trainer trainer(r.spec.train, r.pool, w.factory());
  RunEvaluation out;
  AtomicPath dir(out_dir.empty() ? run_dir / "eval" / (split + "_" + name) : out_dir);
  fs::create_directories(dir.tmp());
  nlohmann::json metrics = nlohmann::json::object();
  Progress bar("evaluate " + split, w.eval.size(), progress);
  for (const auto& s : w.eval) {
    const std::string task = taskName(s.task);
    trainer.loadParameters(files[task]);
    const fs::path pred = dir.target() / (task + "_predictions.json");
    Decoded d = decode(trainer, w, s, pred.string());
    sim::writePredictions(dir.tmp() / pred.filename(), d.predictions, kindOf(s.task));
    metrics[task] = {{"checkpoint", files[task].string()},
                     {"iteration", trainer.iteration()},
                     {"tasks", s.file.string()},
                     {"metrics", sim::reportToJson(d.report, true)}};
    out.reports[task] = std::move(d.report);
    out.predictions[task] = pred;
    out.checkpoints[task] = files[task];
    out.iterations[task] = trainer.iteration();
    bar.tick();
  }
  bar.finish();
  writeJsonAtomic(dir.tmp() / "metrics.json", metrics);
  dir.commit();
  return out;
}

std::vector<sim::PolicyEpisode> decodeTaskFile(const fs::path& run_dir, const fs::path& task_file,
                                               const std::string& checkpoint) {
  OpenedRun r = openRun(run_dir, {}, {task_file});
  const Slice& s = r.world.eval.at(0);
  if (r.pool.empty()) return {};
  Trainer trainer(r.spec.train, r.pool, r.world.factory());
  trainer.loadParameters(resolveCheckpoint(run_dir, checkpoint, s.task));
  Decoded d = decode(trainer, r.world, s, task_file.string(), /*with_probabilities=*/true);
  std::vector<sim::PolicyEpisode> out(d.predictions.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].prediction = std::move(d.predictions[i]);
    out[i].probabilities = std::move(d.probabilities[i]);
  }
  return out;
}

}  // namespace emnav::agent
