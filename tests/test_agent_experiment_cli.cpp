// `emnav experiment --plan table1 --seeds 1,2` end to end at toy size: stopped after 2 of 4
// iterations every run is left to resume, and a rerun resumes each from its checkpoint; a third
// run trains nothing and reuses every evaluation; a changed setting or changed data makes the
// run folders refuse to resume, with one line naming the folder and what changed; tables.md is
// what experimentTables computes from results.csv, and a cell recomputed by hand is in it.
#include "agent/experiment/experiment_plan.h"
#include "agent/experiment/experiment_results.h"
#include "agent/experiment/experiment_tables.h"
#include "assets/core/atomic_file.h"

#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace emnav::agent;

namespace {

int run(const std::string& args, std::string* out) {
  const emnav::testkit::RunResult r = emnav::testkit::runEmnav(args);
  *out = r.out + r.err;
  return r.code;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

int lastIteration(const fs::path& jsonl) {
  std::ifstream in(jsonl);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? -1 : nlohmann::json::parse(last).value("iteration", -1);
}

}  // namespace

TEST(ExperimentCli, TrainsResumesSkipsRefusesAndTablesComeFromResults) {
  const fs::path dir = fs::temp_directory_path() / ("emnav_experiment_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string toy =
      " --train-houses 3 --val-houses 1 --test-houses 1 --iterations 4 --eval-every 2 "
      "--view-size 32x24 --vision-epochs 1 --vln-per-house 3 --ndh-per-house 1";
  const std::string args = "experiment --plan table1 --seeds 1,2 --out " + dir.string() + toy;
  std::string out;

  // Interrupted: every run stops at iteration 2 with a checkpoint and no finished.json.
  ASSERT_EQ(run(args + " --batch-size 8 --stop-after-iterations 2", &out), 0) << out;
  EXPECT_EQ(count(out, "stopped "), 12) << out;
  EXPECT_NE(out.find("0 of 12 runs finished"), std::string::npos) << out;
  const fs::path mt = dir / "runs" / "env-loss=agnostic_task=vln+ndh-seed2";
  EXPECT_EQ(lastIteration(mt / "train.jsonl"), 2);
  EXPECT_TRUE(fs::exists(mt / "checkpoints" / "last.pt"));
  EXPECT_FALSE(fs::exists(mt / "finished.json"));

  // Resumed from iteration 2, each run finishes at 4; the selection covers both evaluations.
  ASSERT_EQ(run(args + " --batch-size 8", &out), 0) << out;
  EXPECT_EQ(count(out, "resuming "), 12) << out;
  EXPECT_EQ(count(out, "  finished "), 12) << out;
  EXPECT_EQ(lastIteration(mt / "train.jsonl"), 4);
  EXPECT_EQ(lastIteration(mt / "metrics.jsonl"), 4);
  const int selected = emnav::readJson(mt / "checkpoints" / "best.json")["iteration"];
  EXPECT_TRUE(selected == 2 || selected == 4) << selected;
  const std::string csv = emnav::readFile(dir / "results.csv");

  // Finished: nothing trains, every evaluation is reused, same results. One run's record is
  // from before a setting existed (ndh_reward, added later at its default "room"): still done.
  {
    auto record = emnav::readJson(mt / "experiment.json");
    ASSERT_EQ(record["settings"]["ndh_reward"], "room");
    record["settings"].erase("ndh_reward");
    emnav::writeJsonAtomic(mt / "experiment.json", record);
  }
  ASSERT_EQ(run(args + " --batch-size 8", &out), 0) << out;
  EXPECT_EQ(count(out, "  done "), 12) << out;
  EXPECT_EQ(count(out, "training "), 0) << out;
  EXPECT_EQ(emnav::readFile(dir / "results.csv"), csv);

  // tables.md is experimentTables of results.csv; one cell by hand: MT-RCM + EnvAg's VLN SR on
  // test over seeds 1 and 2, in %.
  const auto rows = resultsFromCsv(csv, "results.csv");
  const std::string tables = emnav::readFile(dir / "tables.md");
  EXPECT_EQ(experimentTables(rows, planNamed("table1"), {(dir / "results.csv").string()}), tables);
  std::vector<double> sr;
  int baselines = 0;
  for (const auto& r : rows) {
    if (r.config == "mt-envag" && r.split == "test" && r.task == "vln" && r.house == "*")
      sr.push_back(r.metrics.at("sr"));
    baselines += r.agent == "shortest" && r.house == "*";
  }
  EXPECT_EQ(baselines, 6);  // 3 splits x 2 tasks
  ASSERT_EQ(sr.size(), 2u);
  const double mean = 50 * (sr[0] + sr[1]), sd = std::sqrt(2.0) * 50 * std::fabs(sr[0] - sr[1]);
  char cell[128];
  std::snprintf(cell, sizeof cell, "%.1f ± %.1f (%.1f, %.1f)", mean, sd, 100 * sr[0], 100 * sr[1]);
  const auto row = tables.find("| MT-RCM + EnvAg |");
  ASSERT_NE(row, std::string::npos) << tables;
  EXPECT_NE(tables.substr(row, tables.find('\n', row) - row).find(cell), std::string::npos) << cell << "\n" << tables;
  EXPECT_NE(tables.find("### Claim 1:"), std::string::npos);
  EXPECT_NE(tables.find("### Claim 5:"), std::string::npos);

  // Changed settings: one line naming the run folder and the setting.
  ASSERT_EQ(run(args + " --batch-size 4", &out), 1) << out;
  EXPECT_NE(
      out.find("runs/env-loss=none_task=vln-seed1: refusing to resume: its 'settings/train/batch_size' was 8, now 4"),
      std::string::npos)
      << out;
  // Changed data (other houses and tasks from another data seed): refused too.
  ASSERT_EQ(run(args + " --batch-size 8 --data-seed 2", &out), 1) << out;
  EXPECT_NE(out.find("refusing to resume: its 'data/"), std::string::npos) << out;
  EXPECT_EQ(count(out, "emnav: error"), 1);  // one error line
  fs::remove_all(dir);
}

TEST(ExperimentCli, BadInputExitsWithOneLine) {
  std::string out;
  EXPECT_EQ(run("experiment --plan nosuch --out /tmp/emnav_exp_bad", &out), 2) << out;
  EXPECT_EQ(run("experiment --plan table1 --out /tmp/emnav_exp_bad --seeds 1,x", &out), 1) << out;
  EXPECT_NE(out.find("--seeds"), std::string::npos) << out;
  EXPECT_EQ(run("experiment --plan table1 --out /tmp/emnav_exp_bad --seeds 1,1", &out), 1) << out;
  EXPECT_NE(out.find("given twice"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists("/tmp/emnav_exp_bad"));
}
