// EMNAV_CHECK: a broken invariant ends the process with its own exit code and a message that
// names the place and the condition, unlike emnav::Error (bad input, exit 1 from the CLI).
#include "assets/core/check.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

int at(const std::vector<int>& v, std::size_t i) {
  EMNAV_CHECK(i < v.size(), "index " + std::to_string(i) + " of " + std::to_string(v.size()));
  return v[i];
}

}  // namespace

TEST(Check, PassingCheckCostsNothingVisible) { EXPECT_EQ(at({4, 5, 6}, 2), 6); }

TEST(Check, BrokenInvariantExitsWithItsOwnCodeAndSaysWhere) {
  EXPECT_EXIT(at({4, 5, 6}, 3), ::testing::ExitedWithCode(emnav::kCheckExitCode),
              "emnav: internal error at .*test_assets_check.cpp:[0-9]+: i < v.size\\(\\): index 3 of 3");
}

TEST(Check, IsNotAnErrorThatCallersCouldCatch) {
  // A catch of emnav::Error (as the CLI has) must not turn a bug into a "bad input" line.
  EXPECT_EXIT(
      {
        try {
          at({}, 0);
        } catch (const emnav::Error&) {
          std::_Exit(1);
        }
      },
      ::testing::ExitedWithCode(3), "internal error");
  EXPECT_NE(emnav::kCheckExitCode, 1);
  EXPECT_NE(emnav::kCheckExitCode, 2);
}
