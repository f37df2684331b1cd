#include "agent/run/run_world.h"

#include "assets/core/error.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/connectivity.h"

#include <set>

namespace fs = std::filesystem;

namespace emnav::agent {

namespace {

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

}  // namespace

Trainer::EnvFactory RunWorld::factory() const {
  std::shared_ptr<const GraphTaskSet> s = set;
  auto r = recorder;
  return [s, r] { return std::make_unique<RecordingEnvironment>(s, r); };
}

fs::path taskFilePath(const fs::path& dir, Task t, const std::string& split) {
  return dir / ((t == Task::kVln ? "R2R_" : "NDH_") + split + ".json");
}

std::vector<Task> runTasks(const RunSpec& spec) {
  std::vector<Task> out;
  for (const auto& t : spec.task_names) out.push_back(parseTask(t));
  return out;
}

TextOptions textOptions(const RunSpec& spec) {
  return {sim::parseNdhInputs(spec.ndh_inputs), spec.max_tokens, spec.ndh_newest_first};
}

RunWorld loadWorld(const RunSpec& spec, bool with_train, const std::vector<std::string>& eval_splits,
                   const std::vector<fs::path>& task_files) {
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

}  // namespace emnav::agent
