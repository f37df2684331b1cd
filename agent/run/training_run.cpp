#include "agent/run/training_run.h"

#include "agent/distributed/async_training.h"
#include "agent/run/best_checkpoints.h"
#include "agent/run/decoding.h"
#include "agent/run/run_baselines.h"
#include "agent/run/run_dir.h"
#include "agent/run/run_world.h"
#include "agent/run/selected_checkpoint.h"
#include "agent/train/process_group.h"
#include "agent/train/runtime.h"
#include "agent/train/trainer.h"
#include "agent/train/training_pool.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "sim/tasks/task_predictions.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace fs = std::filesystem;

namespace emnav::agent {

namespace {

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

// agent/README.md, "The view CNN": the model loads the CNN from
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
  const bool async = job && job->mode == JobMode::kAsync;
  const bool writer = !job || job->env.rank == 0;
  const int workers = !job ? spec_in.train.workers : async ? job->env.world_size - 1 : job->env.world_size;
  // The job's shape first: it decides the workers the spec is then checked with.
  if (async && workers < 1)
    throw Error("training job", "--distributed async needs a learner and at least one actor (WORLD_SIZE >= 2)");
  RunSpec spec = checkedSpec(spec_in);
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

}  // namespace emnav::agent
