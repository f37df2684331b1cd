// The released R2R and CVDN NDH files in ../shared/data/mp3d: every file loads, every path is a
// walk on its real Matterport graph, and the shortest-path agent shipped with MatterSim scores
// SR = SPL = 1 on R2R val_unseen (as the official eval.py does).
#include "sim/eval/metrics_eval.h"
#include "sim/nav/connectivity.h"
#include "sim/nav/nav_graph.h"
#include "sim/tasks/task.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace emnav::sim;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(EMNAV_SHARED_DATA) / "mp3d";

#define SKIP_WITHOUT_DATA()                \
  if (!fs::exists(kData / "connectivity")) \
  GTEST_SKIP() << "no real data at " << kData.string() << " (../shared/data is optional)"

const GraphMap& graphs() {
  static const GraphMap g = [] {
    const auto loaded = loadGraphs(kData / "connectivity");
    return GraphMap(loaded.begin(), loaded.end());
  }();
  return g;
}

}  // namespace

TEST(TasksRealData, EveryR2RFileLoadsAndItsPathsAreWalksOnTheRealGraphs) {
  SKIP_WITHOUT_DATA();
  const std::pair<const char*, std::size_t> files[] = {
      {"R2R_train.json", 4675}, {"R2R_val_seen.json", 340}, {"R2R_val_unseen.json", 783}, {"R2R_test.json", 1391}};
  for (const auto& [name, count] : files) {
    const TaskFile tf = loadTaskFile(kData / "tasks" / "R2R" / name);
    EXPECT_EQ(tf.kind, TaskKind::kVLN);
    EXPECT_EQ(tf.r2r.size(), count) << name;
    EXPECT_NO_THROW(validateTaskFile(tf, graphs())) << name;
    std::size_t instructions = 0;
    for (const auto& e : tf.r2r) instructions += e.instructions.size();
    EXPECT_EQ(tf.tasks.size(), instructions);
  }
  // R2R's `distance` is the path's length on the graph, rounded to cm.
  const TaskFile vu = loadTaskFile(kData / "tasks" / "R2R" / "R2R_val_unseen.json");
  for (const auto& e : vu.r2r) {
    const NavGraph& g = *graphs().at(e.scan);
    std::vector<int> p;
    for (const auto& v : e.path) p.push_back(g.index(v));
    ASSERT_TRUE(e.distance.has_value());
    EXPECT_NEAR(geodesicPathLength(g, p), *e.distance, 0.006) << e.path_id;
  }
  EXPECT_EQ(vu.tasks[0].id, "4332_0");
}

TEST(TasksRealData, EveryNdhFileLoadsAndItsPathsAreWalksOnTheRealGraphs) {
  SKIP_WITHOUT_DATA();
  const std::pair<const char*, std::size_t> files[] = {{"NDH_val_seen.json", 382}, {"NDH_val_unseen.json", 907}};
  for (const auto& [name, count] : files) {
    const TaskFile tf = loadTaskFile(kData / "tasks" / "NDH" / name);
    EXPECT_EQ(tf.kind, TaskKind::kNDH);
    ASSERT_EQ(tf.ndh.size(), count) << name;
    EXPECT_EQ(tf.tasks.size(), count);
    EXPECT_NO_THROW(validateTaskFile(tf, graphs())) << name;
    for (const auto& e : tf.ndh) {
      EXPECT_EQ(e.start_pano.pano, e.planner_path.front());
      EXPECT_EQ(e.player_path.front(), e.planner_path.front());
      EXPECT_EQ(e.dialog_history.size() % 2, 0u);
    }
  }
}

TEST(TasksRealData, ParserFixturesLoad) {
  SKIP_WITHOUT_DATA();
  const TaskFile small = loadTaskFile(kData / "fixtures" / "R2R_small_split.json");
  ASSERT_EQ(small.r2r.size(), 2u);
  EXPECT_EQ(small.r2r[0].extra.value("label", 0), 1);  // VALAN's extra field survives
  EXPECT_EQ(r2rToJson(small.r2r[0])["label"], 1);
  const TaskFile ndh = loadTaskFile(kData / "fixtures" / "NDH_synthetic_small_split.json");
  EXPECT_EQ(ndh.kind, TaskKind::kNDH);
  ASSERT_EQ(ndh.ndh.size(), 2u);
  EXPECT_EQ(ndh.tasks[0].instruction,
            "<TAR> fireplace <NAV> Hi. Which room do I have to go to? <ORA> hello <NAV> Hi.Where shoul I go to? "
            "<ORA> go to the room with fireplace");
  EXPECT_EQ(loadTaskFile(kData / "fixtures" / "R2R_3scans.json").kind, TaskKind::kVLN);
}

TEST(TasksRealData, ShortestAgentFixtureScoresSrAndSplOne) {
  SKIP_WITHOUT_DATA();
  const TaskFile tf = loadTaskFile(kData / "tasks" / "R2R" / "R2R_val_unseen.json");
  const fs::path pred_file = kData / "fixtures" / "val_unseen_shortest_agent.json";
  const auto preds = readPredictions(pred_file);
  ASSERT_EQ(preds.size(), 2349u);
  const EvalReport r = evaluatePredictions(tf.tasks, graphs(), preds, pred_file.string());
  EXPECT_EQ(r.mean.episodes, 2349);
  EXPECT_DOUBLE_EQ(r.mean.sr, 1.0);
  EXPECT_NEAR(r.mean.spl, 1.0, 1e-6);
  EXPECT_NEAR(r.mean.ne, 0.0, 1e-6);
  EXPECT_NEAR(r.mean.osr, 1.0, 1e-9);
}

TEST(TasksRealData, NdhSeq2seqResultsScore) {
  SKIP_WITHOUT_DATA();
  // CVDN's seq2seq agent on val_seen: keyed by integer inst_idx; all its viewpoints are real.
  const TaskFile tf = loadTaskFile(kData / "tasks" / "NDH" / "NDH_val_seen.json");
  const fs::path pred_file = kData / "fixtures" / "NDH_val_seen_seq2seq_results.json";
  const EvalReport r = evaluatePredictions(tf.tasks, graphs(), readPredictions(pred_file), pred_file.string());
  EXPECT_EQ(r.mean.episodes, 382);
  EXPECT_TRUE(r.mean.ndh);
  // A learnt agent makes some progress but is far from the planner's goal on average.
  EXPECT_GT(r.mean.progress, 0.0);
  EXPECT_LT(r.mean.sr, 0.9);
}
