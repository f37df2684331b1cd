// The parts trainRun is made of, on their own (agent/run/run_dir.h, training_pool.h,
// best_checkpoints.h): a resumed run's logs keep the lines up to its checkpoint; a folder
// with a run cannot be started again nor one without a run resumed; the mixture draws the
// asked counts per task, in file order; best checkpoints are chosen on val_unseen (else the
// last eval split) by SPL / goal progress, a tie keeping the earlier, and a resumed run
// knows the best values logged so far; the one checkpoint of every task (best.pt) is chosen by
// the mean of VLN SPL and NDH progress / shortest's on a known history, and survives a resume.
#include "agent/run/best_checkpoints.h"
#include "agent/run/run_dir.h"
#include "agent/run/selected_checkpoint.h"
#include "agent/train/training_pool.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tests/support/error_of.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <tuple>

using namespace emnav;
using namespace emnav::agent;
using emnav::test::errorOf;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("emnav_run_parts_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<Episode> episodes(Task task, int n) {
  std::vector<Episode> out;
  for (int i = 0; i < n; ++i) {
    Episode e;
    e.id = std::string(taskName(task)) + std::to_string(i), e.task = task;
    out.push_back(e);
  }
  return out;
}

std::vector<std::string> ids(const std::vector<Episode>& pool) {
  std::vector<std::string> out;
  for (const auto& e : pool) out.push_back(e.id);
  return out;
}

json metricsLine(int it, const std::string& split, const std::string& task, double value) {
  const char* metric = task == "vln" ? "spl" : "progress";
  return {{"iteration", it}, {"split", split}, {"task", task}, {"metrics", {{metric, value}}}};
}

}  // namespace

TEST(AgentRunParts, RunDirStartsResumesAndKeepsTheLogsUpToTheCheckpoint) {
  const fs::path root = freshDir("dir");
  RunDir dir(root);
  dir.checkStart(false);
  EXPECT_EQ(errorOf([&] { dir.checkStart(true); }),
            (root / "config.json").string() + ": --resume: not a training run (no config.json)");
  dir.write(RunSpec{}, Vocabulary(), {{"x", 1}});
  for (const char* f : {"config.json", "vocab.json", "run_info.json", "metrics.jsonl", "train.jsonl"})
    EXPECT_TRUE(fs::is_regular_file(root / f)) << f;
  EXPECT_TRUE(fs::is_directory(root / "predictions"));
  EXPECT_NE(errorOf([&] { dir.checkStart(false); }).find("pass --resume"), std::string::npos);
  dir.checkStart(true);  // no last.pt yet (killed before the first): resumable, from iteration 0

  for (int it = 1; it <= 5; ++it) dir.appendTrain({{"iteration", it}});
  dir.appendMetrics({metricsLine(2, "val_unseen", "vln", 0.1), metricsLine(2, "val_seen", "vln", 0.2)});
  dir.appendMetrics({metricsLine(4, "val_unseen", "vln", 0.3)});
  EXPECT_EQ(dir.predictionFile("val_seen", "ndh", 40), root / "predictions" / "val_seen_ndh_40.json");

  RunDir resumed(root);
  resumed.keepLogsUpTo(3);
  ASSERT_EQ(resumed.metricsLog().size(), 2u);
  EXPECT_EQ(resumed.metricsLog()[1]["split"], "val_seen");
  resumed.appendTrain({{"iteration", 4}});
  std::string train = readFile(root / "train.jsonl");
  EXPECT_EQ(train, "{\"iteration\":1}\n{\"iteration\":2}\n{\"iteration\":3}\n{\"iteration\":4}\n");
  // The settings that change the parameters must match; the others may.
  RunSpec other;
  other.iterations = 9, other.train.threads = 7;
  resumed.checkResumable(other, Vocabulary());
  other.train.learner.gamma = 0.5;
  EXPECT_EQ(errorOf([&] { resumed.checkResumable(other, Vocabulary()); }),
            (root / "config.json").string() + ": --resume: '/train/learner/gamma' is 0.9 in the run but 0.5 now");
  const Vocabulary other_words(std::vector<std::string>{"left"});
  EXPECT_NE(errorOf([&] { resumed.checkResumable(RunSpec{}, other_words); }).find("different vocabulary"),
            std::string::npos);
}

TEST(AgentRunParts, TrainingPoolIsEveryEpisodeOrTheAskedMixture) {
  const auto vln = episodes(Task::kVln, 10), ndh = episodes(Task::kNdh, 4);
  const std::vector<TrainEpisodes> both = {{Task::kVln, "R2R_train.json", &vln}, {Task::kNdh, "NDH_train.json", &ndh}};
  RunSpec spec;
  auto pool = trainingPool(both, spec);
  ASSERT_EQ(pool.size(), 14u);
  EXPECT_EQ(pool.front().id, "vln0");
  EXPECT_EQ(pool.back().id, "ndh3");
  EXPECT_EQ(poolCounts(pool), json({{"vln", 10}, {"ndh", 4}}));

  spec.total_paths = 5, spec.vln_fraction = 0.4;
  pool = trainingPool(both, spec);
  EXPECT_EQ(poolCounts(pool), json({{"vln", 2}, {"ndh", 3}}));
  EXPECT_LT(std::stoi(pool[0].id.substr(3)), std::stoi(pool[1].id.substr(3)));  // file order
  EXPECT_EQ(ids(pool), ids(trainingPool(both, spec)));                          // the same draw for the same seed
  spec.total_paths = 20;
  EXPECT_NE(errorOf([&] { trainingPool(both, spec); }).find("NDH_train.json"), std::string::npos);  // 12 of 4
  spec.total_paths = 5;
  EXPECT_NE(errorOf([&] { trainingPool({both[1]}, spec); }).find("--task does not include vln"), std::string::npos);
  const std::vector<Episode> none;
  EXPECT_EQ(errorOf([&] {
              trainingPool({{Task::kVln, "R2R_train.json", &none}}, RunSpec{});
            }),
            "run spec: no training episodes selected");
}

TEST(AgentRunParts, BestCheckpointsFollowTheSelectionSplitAndSurviveAResume) {
  const fs::path root = freshDir("best");
  RunDir dir(root);
  EXPECT_EQ(BestCheckpoints({"val_seen", "val_unseen", "test"}, dir).split(), "val_unseen");
  EXPECT_EQ(BestCheckpoints({"val_seen", "train"}, dir).split(), "train");
  EXPECT_EQ(BestCheckpoints({}, dir).split(), "");

  BestCheckpoints best({"val_seen", "val_unseen"}, dir);
  fs::create_directories(dir.checkpointDir());
  std::vector<fs::path> saved;
  auto save = [&](const fs::path& f) {
    saved.push_back(f);
    writeFileAtomic(f, "parameters");
  };
  best.consider("val_seen", Task::kVln, {{"spl", 0.9}}, save);  // not the selection split
  best.consider("val_unseen", Task::kVln, {{"spl", 0.3}}, save);
  best.consider("val_unseen", Task::kVln, {{"spl", 0.3}}, save);  // a tie keeps the earlier
  best.consider("val_unseen", Task::kNdh, {{"progress", 1.5}, {"spl", 9.0}}, save);
  best.consider("val_unseen", Task::kVln, {{"spl", 0.5}}, save);
  EXPECT_EQ(saved,
            (std::vector<fs::path>{dir.bestCheckpoint("vln"), dir.bestCheckpoint("ndh"), dir.bestCheckpoint("vln")}));
  EXPECT_EQ(best.files().at("vln"), root / "checkpoints" / "best_vln.pt");

  // Resumed: the logged values count, and only files that exist are reported.
  BestCheckpoints again({"val_seen", "val_unseen"}, dir);
  fs::remove(dir.bestCheckpoint("ndh"));
  again.restore({metricsLine(2, "val_unseen", "vln", 0.5), metricsLine(2, "val_seen", "ndh", 9.0),
                 metricsLine(2, "val_unseen", "ndh", 1.5)});
  EXPECT_EQ(again.files().size(), 1u);
  saved.clear();
  again.consider("val_unseen", Task::kVln, {{"spl", 0.4}}, save);
  again.consider("val_unseen", Task::kNdh, {{"progress", 1.6}}, save);
  EXPECT_EQ(saved, std::vector<fs::path>{dir.bestCheckpoint("ndh")});
  fs::remove_all(root.parent_path());
}

// A multitask history on val_unseen with the shortest agent's NDH progress 8 m: scores
// (SPL + progress / 8) / 2 per iteration are 0.25, 0.5, 0.5 (a tie), 0.4375 (values exact in
// binary); iteration 200 wins although 300 has the best SPL and 400 the best progress.
TEST(AgentRunParts, SelectedCheckpointIsTheBestMeanOfNormalisedTasksAndSurvivesAResume) {
  const fs::path root = freshDir("selected");
  RunDir dir(root);
  fs::create_directories(dir.checkpointDir());
  const SelectionCriterion c{{"vln", "ndh"}, 8.0};
  EXPECT_DOUBLE_EQ(c.normalised("ndh", {{"progress", 2.0}, {"spl", 0.9}}), 0.25);
  EXPECT_DOUBLE_EQ(c.normalised("vln", {{"spl", 0.4}, {"progress", 7.0}}), 0.4);
  EXPECT_FALSE(c.score({{"vln", {{"spl", 0.4}}}}).has_value());  // NDH missing
  const std::vector<std::tuple<int, double, double>> history = {
      {100, 0.25, 2.0}, {200, 0.5, 4.0}, {300, 0.75, 2.0}, {400, 0.125, 6.0}};
  std::vector<json> lines;
  for (const auto& [it, spl, progress] : history) {
    lines.push_back(metricsLine(it, "val_unseen", "vln", spl));
    lines.push_back(metricsLine(it, "val_unseen", "ndh", progress));
    lines.push_back(metricsLine(it, "val_seen", "vln", 1.0));  // never the selection split
  }
  std::vector<std::int64_t> saved_at;
  SelectedCheckpoint live(c, "val_unseen", dir);
  for (std::size_t i = 0; i < history.size(); ++i) {
    const auto& [it, spl, progress] = history[i];
    live.consider("val_seen", it, {{"vln", {{"spl", 1.0}}}, {"ndh", {{"progress", 8.0}}}},
                  [&](const fs::path&) { ADD_FAILURE() << "val_seen selected"; });
    live.consider("val_unseen", it, {{"vln", {{"spl", spl}}}, {"ndh", {{"progress", progress}}}},
                  [&, it = it](const fs::path& f) {
                    EXPECT_EQ(f, root / "checkpoints" / "best.pt");
                    writeFileAtomic(f, "parameters");
                    saved_at.push_back(it);
                  });
  }
  EXPECT_EQ(saved_at, (std::vector<std::int64_t>{100, 200}));
  EXPECT_EQ(live.iteration(), 200);
  EXPECT_DOUBLE_EQ(live.score(), 0.5);
  const json record = readJson(dir.selectionFile());
  EXPECT_EQ(record["iteration"], 200);
  EXPECT_DOUBLE_EQ(record["normalised"]["ndh"].get<double>(), 0.5);

  // Resumed after iteration 400: the same selection from the log; a later 0.4375 does not replace it.
  SelectedCheckpoint resumed(c, "val_unseen", dir);
  resumed.restore(lines);
  EXPECT_EQ(resumed.iteration(), 200);
  EXPECT_DOUBLE_EQ(resumed.score(), 0.5);
  resumed.consider("val_unseen", 500, {{"vln", {{"spl", 0.5}}}, {"ndh", {{"progress", 3.0}}}},
                   [&](const fs::path&) { ADD_FAILURE() << "0.4375 replaced 0.5"; });
  int saves = 0;
  resumed.consider("val_unseen", 600, {{"vln", {{"spl", 0.75}}}, {"ndh", {{"progress", 4.0}}}},
                   [&](const fs::path&) { ++saves; });
  EXPECT_EQ(saves, 1);
  EXPECT_EQ(resumed.iteration(), 600);

  // A single-task run: that task's normalised value alone (NDH: 6 / 8 at iteration 400).
  SelectedCheckpoint ndh_only({{"ndh"}, 8.0}, "val_unseen", dir);
  ndh_only.restore(lines);
  EXPECT_EQ(ndh_only.iteration(), 400);
  EXPECT_DOUBLE_EQ(ndh_only.score(), 0.75);
  fs::remove_all(root.parent_path());
}
