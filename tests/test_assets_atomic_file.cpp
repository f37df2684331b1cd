// Atomic outputs after a kill -9 (issue #22): what a killed process left under a temporary
// name goes when the target is next written, a live process's temporaries stay, and a folder
// replacing a folder is swapped in one step.
#include "assets/core/atomic_file.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

// The pid of a process that has exited and been reaped: no process has it (until reused).
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) std::_Exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST(AtomicFile, TemporariesOfAKilledProcessGoWhenTheTargetIsNextWritten) {
  const fs::path dir = testkit::scratchDir("atomic_stale");
  const std::string dead = std::to_string(deadPid()), live = std::to_string(::getppid());
  const fs::path stale_file = dir / ("a.json.tmp." + dead + ".0");
  const fs::path stale_dir = dir / ("house_001.tmp." + dead + ".3");
  const fs::path live_file = dir / ("a.json.tmp." + live + ".1");  // a running writer's
  const fs::path other = dir / ("b.json.tmp." + dead + ".2");      // another target's
  write(stale_file, "{\"half");
  write(stale_dir / "house.glb", "half");
  write(live_file, "{\"being written");
  write(other, "{");

  writeFileAtomic(dir / "a.json", "{}\n");
  EXPECT_EQ(readFile(dir / "a.json"), "{}\n");
  EXPECT_FALSE(fs::exists(stale_file));
  EXPECT_TRUE(fs::exists(live_file));
  EXPECT_TRUE(fs::exists(other));  // b.json was not written: its leftovers wait for it
  EXPECT_TRUE(fs::exists(stale_dir));

  AtomicPath house(dir / "house_001");
  fs::create_directories(house.tmp());
  write(house.tmp() / "house.glb", "whole");
  house.commit();
  EXPECT_FALSE(fs::exists(stale_dir));
  EXPECT_EQ(readFile(dir / "house_001" / "house.glb"), "whole");
  fs::remove_all(dir);
}

// A folder replacing a folder: the new contents, nothing of the old, no temporary left.
TEST(AtomicFile, AFolderReplacesAFolderWhole) {
  const fs::path dir = testkit::scratchDir("atomic_swap");
  write(dir / "out" / "old.txt", "old");
  {
    AtomicPath out(dir / "out");
    write(out.tmp() / "new.txt", "new");
    out.commit();
  }
  EXPECT_EQ(readFile(dir / "out" / "new.txt"), "new");
  EXPECT_FALSE(fs::exists(dir / "out" / "old.txt"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}
