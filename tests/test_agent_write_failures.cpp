// Writes that fail (issue #22): under a file-size limit (ulimit -f, which fails writes as a
// full disk does) and into a read-only file system (a bind mount in a private mount namespace),
// gen-houses, graph, gen-tasks, features and train each give one line naming the file and the
// reason, exit 1, and leave no temporaries; what they leave under final names is whole.
#include "assets/core/atomic_file.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Houses, tasks and features made once, without limits: the commands' inputs.
struct Inputs {
  fs::path root, houses, tasks, features;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs i;
    i.root = testkit::scratchDir("write_failures");
    i.houses = i.root / "houses", i.tasks = i.root / "tasks", i.features = i.root / "features";
    for (const std::string& args :
         {"gen-houses --count 3 --out " + q(i.houses),
          "gen-tasks --houses " + q(i.houses) + " --out " + q(i.tasks) + " --vln-per-house 3 --ndh-per-house 1",
          "features --houses " + q(i.houses) + " --graphs " + q(i.tasks / "graphs") + " --out " + q(i.features) +
              " --width 32 --height 24 --epochs 1 --no-progress"}) {
      const auto r = testkit::runEmnav(args, i.root / "log");
      if (r.code != 0) ADD_FAILURE() << args << ": " << r.err;
    }
    return i;
  }();
  return in;
}

// Each command, writing into `out`.
std::vector<std::pair<std::string, std::string>> commands(const fs::path& out) {
  const Inputs& in = inputs();
  return {
      {"gen-houses", "gen-houses --count 2 --out " + q(out / "houses")},
      {"graph",
       "graph --scene " + q(in.houses / "train_000" / "house.glb") + " --out " + q(out / "graphs") + " --no-image"},
      {"gen-tasks",
       "gen-tasks --houses " + q(in.houses) + " --out " + q(out / "tasks") + " --vln-per-house 3 --ndh-per-house 1"},
      {"features", "features --houses " + q(in.houses) + " --graphs " + q(in.tasks / "graphs") + " --out " +
                       q(out / "features") + " --width 32 --height 24 --epochs 1 --no-progress"},
      {"train", "train --out " + q(out / "run") + " --houses " + q(in.houses) + " --tasks " + q(in.tasks) +
                    " --features " + q(in.features / "features.bin") + " --iterations 4 --batch-size 8"},
  };
}

// No temporaries under `dir`, and every JSON file there parses.
void expectNothingHalfWritten(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
    if (e.is_regular_file() && e.path().extension() == ".json") EXPECT_NO_THROW(readJson(e.path())) << e.path();
  }
}

void expectOneLineError(const testkit::RunResult& r, const std::string& reason) {
  EXPECT_EQ(r.code, 1) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.rfind("emnav: error: /", 0), 0u) << r.err;  // a path first
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;     // one line
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".tmp."), std::string::npos) << r.err;  // the final name, not the staging one
}

}  // namespace

// A 16 KB file-size limit: every command has a file larger than that to write.
TEST(WriteFailures, AFileSizeLimitGivesOneLineAndNoTemporaries) {
  const fs::path out = inputs().root / "limited";
  for (const auto& [name, args] : commands(out)) {
    SCOPED_TRACE(name);
    const auto r = testkit::runEmnav(args, inputs().root / ("log_" + name), "ulimit -f 16; ");
    expectOneLineError(r, "(File too large)");
    expectNothingHalfWritten(out);
  }
}

// A read-only output folder (as root, chmod stops nothing): a bind mount, remounted read-only,
// in a mount namespace of the command's own, so nothing outlives it.
TEST(WriteFailures, AReadOnlyFolderGivesOneLine) {
  const fs::path ro = inputs().root / "readonly";
  fs::create_directories(ro);
  const std::string wrap = "unshare -m sh -c 'mount --bind " + ro.string() + " " + ro.string() +
                           " && mount -o remount,ro,bind " + ro.string() + " && exec \"$0\" \"$@\"' ";
  if (std::system(("unshare -m sh -c 'mount --bind " + ro.string() + " " + ro.string() + "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot make a private read-only bind mount here (needs root with CAP_SYS_ADMIN)";
  for (const auto& [name, args] : commands(ro)) {
    SCOPED_TRACE(name);
    const auto r = testkit::runEmnav(args, inputs().root / ("log_ro_" + name), wrap);
    expectOneLineError(r, "Read-only file system");
  }
  EXPECT_TRUE(fs::is_empty(ro));
}
