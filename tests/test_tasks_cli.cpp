// `emnav eval` end to end on the real R2R val_unseen data: the shortest-agent fixture and
// the stop baseline, and a bad prediction file (exit 1, one line, nothing written).
#include "assets/core/atomic_file.h"

#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(EMNAV_SHARED_DATA) / "mp3d";

int run(const std::string& args, std::string* err = nullptr) {
  const emnav::testkit::RunResult r = emnav::testkit::runEmnav(args);
  if (err) *err = r.err;
  return r.code;
}

}  // namespace

TEST(TasksCli, EvalScoresTheShortestAgentFixtureAndBaselines) {
  if (!fs::exists(kData / "connectivity")) GTEST_SKIP() << "no real data at " << kData.string();
  const fs::path dir = fs::temp_directory_path() / ("emnav_tasks_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string common = "eval --tasks " + (kData / "tasks/R2R/R2R_val_unseen.json").string() + " --graphs " +
                             (kData / "connectivity").string();
  ASSERT_EQ(run(common + " --predictions " + (kData / "fixtures/val_unseen_shortest_agent.json").string() + " --out " +
                (dir / "m.json").string()),
            0);
  const nlohmann::json m = emnav::readJson(dir / "m.json");
  EXPECT_EQ(m["episodes"], 2349);
  EXPECT_DOUBLE_EQ(m["sr"].get<double>(), 1.0);
  EXPECT_NEAR(m["spl"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(m["per_episode"].size(), 2349u);
  EXPECT_TRUE(fs::exists(dir / "config.json"));
  ASSERT_EQ(run(common + " --baseline stop --out " + (dir / "stop.json").string()), 0);
  EXPECT_DOUBLE_EQ(emnav::readJson(dir / "stop.json")["pl"].get<double>(), 0.0);

  // A prediction naming a viewpoint that is not in the graph: exit 1, one line, no output.
  nlohmann::json bad = emnav::readJson(kData / "fixtures/val_unseen_shortest_agent.json");
  bad[5]["trajectory"][1][0] = "not_a_viewpoint";
  emnav::writeJsonAtomic(dir / "bad.json", bad);
  std::string err;
  EXPECT_EQ(
      run(common + " --predictions " + (dir / "bad.json").string() + " --out " + (dir / "bad_m.json").string(), &err),
      1);
  EXPECT_NE(err.find("entry 5"), std::string::npos) << err;
  EXPECT_NE(err.find("not_a_viewpoint"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir / "bad_m.json"));
  // Usage error: neither --predictions nor --baseline.
  EXPECT_EQ(run(common), 2);
  fs::remove_all(dir);
}
