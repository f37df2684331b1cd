// The error contract (assets/core/exit_codes.h): bad input exits 1 with one line naming what is
// wrong; anything else that escapes a command is a bug in emnav and exits 3, saying so.
#include "assets/core/error.h"
#include "assets/core/exit_codes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

using namespace emnav;

namespace {

struct Outcome {
  int code;
  std::string line;
};

Outcome run(const std::function<void()>& body) {
  std::FILE* f = std::tmpfile();
  const int code = runReportingErrors(body, f);
  std::rewind(f);
  char buf[512] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  return {code, std::string(buf, n)};
}

}  // namespace

TEST(ExitCodes, BadInputIsOneAndNamesTheFile) {
  const Outcome e = run([] { throw Error("house.json", "'spacing' must be in [0.5, 10], got 0.2"); });
  EXPECT_EQ(e.code, 1);
  EXPECT_EQ(e.line, "emnav: error: house.json: 'spacing' must be in [0.5, 10], got 0.2\n");
  const Outcome fs_error = run([] { std::filesystem::create_directories("/proc/emnav_no/such"); });
  EXPECT_EQ(fs_error.code, 1);
  EXPECT_EQ(fs_error.line.rfind("emnav: error: /proc/emnav_no/such: cannot create directories", 0), 0u)
      << fs_error.line;
  EXPECT_EQ(run([] {}).code, 0);
}

TEST(ExitCodes, EverythingElseIsABugInEmnavAndExitsThree) {
  const Outcome logic = run([] { throw std::logic_error("Trainer::seekBatch"); });
  EXPECT_EQ(logic.code, 3);
  EXPECT_EQ(logic.line, "emnav: internal error: Trainer::seekBatch (a bug in emnav; please report it)\n");
  EXPECT_EQ(run([] { throw std::bad_alloc(); }).code, 3);
  // A JSON library exception that escaped a reader (readers turn them into emnav::Error).
  const Outcome json = run([] { (void)nlohmann::json::parse("{"); });
  EXPECT_EQ(json.code, 3);
  EXPECT_NE(json.line.find("a bug in emnav"), std::string::npos) << json.line;
  EXPECT_EQ(run([] { throw 7; }).code, 3);
}

TEST(ExitCodes, ABrokenInvariantExitsThreeAtOnce) {
  EXPECT_EXIT(run([] { EMNAV_CHECK(1 + 1 == 3, "arithmetic"); }), ::testing::ExitedWithCode(3),
              "internal error at .*test_assets_exit_codes.cpp:[0-9]+: 1 \\+ 1 == 3: arithmetic");
}
