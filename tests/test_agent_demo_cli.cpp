// `emnav demo` end to end at toy size: every stage runs, summary.json has each split x task
// x agent with the metric keys of `emnav eval --out`, the reference agents score as they
// must (shortest: SR 1, random below it), and a second run reuses every stage.
#include "assets/core/atomic_file.h"

#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

// stdout then stderr in `out`.
int run(const std::string& args, std::string* out = nullptr) {
  const emnav::testkit::RunResult r = emnav::testkit::runEmnav(args);
  if (out) *out = r.out + r.err;
  return r.code;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(DemoCli, ToyRunWritesTheSummaryAndReusesItsWork) {
  const fs::path dir = fs::temp_directory_path() / ("emnav_demo_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string args =
      "demo --out " + dir.string() +
      " --train-houses 2 --val-houses 1 --test-houses 1 --iterations 4 --eval-every 2 --batch-size 8 --view-size 32x24"
      " --vision-epochs 1 --vln-per-house 3 --ndh-per-house 1 --threads 2";
  std::string out;
  ASSERT_EQ(run(args, &out), 0) << out;
  const nlohmann::json s = emnav::readJson(dir / "summary.json");
  for (const char* split : {"val_seen", "val_unseen", "test"})
    for (const char* task : {"vln", "ndh"})
      for (const char* agent : {"agent", "random", "shortest"}) {
        ASSERT_TRUE(s.contains(split) && s[split].contains(task) && s[split][task].contains(agent))
            << split << " " << task << " " << agent;
        const auto& m = s[split][task][agent];
        for (const char* key : {"episodes", "pl", "ne", "sr", "spl", "cls", "ndtw"})
          EXPECT_TRUE(m.contains(key)) << split << " " << task << " " << agent << " " << key;
        if (std::string(task) == "ndh") {
          EXPECT_TRUE(m.contains("progress")) << split << " " << agent;
        }
        EXPECT_FALSE(m.contains("per_episode"));
        EXPECT_GT(m["episodes"].get<int>(), 0);
        const double sr = m["sr"];
        EXPECT_GE(sr, 0.0);
        EXPECT_LE(sr, 1.0);
      }
  // The shortest-path agent reaches every VLN goal; the same episodes are scored for all agents.
  EXPECT_DOUBLE_EQ(s["val_unseen"]["vln"]["shortest"]["sr"].get<double>(), 1.0);
  EXPECT_EQ(s["val_unseen"]["vln"]["agent"]["episodes"], s["val_unseen"]["vln"]["random"]["episodes"]);
  EXPECT_LT(s["val_unseen"]["vln"]["random"]["sr"].get<double>(), 1.0);
  EXPECT_GT(s["val_unseen"]["ndh"]["shortest"]["progress"].get<double>(), 0.0);
  // One agent: every task of every split decoded from the one selected checkpoint; the targets
  // are checked on test.
  EXPECT_EQ(s["checkpoint"].get<std::string>(), (dir / "run" / "checkpoints" / "best.pt").string());
  EXPECT_TRUE(fs::exists(s["checkpoint"].get<std::string>()));
  EXPECT_EQ(s["targets"]["split"], "test");
  EXPECT_EQ(s["targets"]["vln_sr_vs_random"]["agent"], s["test"]["vln"]["agent"]["sr"]);
  for (const char* p : {"features", "vision_model", "run", "tasks"})
    EXPECT_TRUE(fs::exists(s["paths"][p].get<std::string>())) << p;

  // Second run: houses, tasks, features and the trained run are all reused, same table.
  ASSERT_EQ(run(args, &out), 0) << out;
  EXPECT_EQ(count(out, "reusing "), 4) << out;
  const nlohmann::json again = emnav::readJson(dir / "summary.json");
  EXPECT_EQ(again["val_unseen"]["vln"]["agent"], s["val_unseen"]["vln"]["agent"]);
  fs::remove_all(dir);
}

TEST(DemoCli, BadOptionsExitWithOneLine) {
  std::string out;
  EXPECT_EQ(run("demo --out /tmp/emnav_demo_bad --train-houses 0", &out), 2) << out;
  const fs::path blocker = fs::temp_directory_path() / ("emnav_demo_blocker_" + std::to_string(::getpid()));
  emnav::writeFileAtomic(blocker, "not a folder");
  EXPECT_EQ(run("demo --out " + blocker.string() + " --train-houses 2 --iterations 1", &out), 1) << out;
  EXPECT_EQ(count(out, "\n"), 1) << out;
  fs::remove(blocker);
}
