#include "agent/run/run_evaluation.h"

#include "agent/formats/feature_file.h"
#include "agent/run/decoding.h"
#include "agent/run/run_dir.h"
#include "agent/run/run_world.h"
#include "agent/train/runtime.h"
#include "agent/train/trainer.h"
#include "agent/vision/vision_features.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "sim/tasks/task_predictions.h"

namespace fs = std::filesystem;

namespace emnav::agent {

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
