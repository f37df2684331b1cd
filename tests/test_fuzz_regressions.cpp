// Inputs that broke a reader under tools/fuzz.sh (issue #22), rebuilt from emnav's own files:
// each must now be emnav's one-line error naming the file, not a crash, a hang or a message
// broken over lines.
#include "agent/formats/run_spec.h"
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/importer.h"
#include "assets/sweethome_home.h"
#include "assets/zip_archive.h"
#include "sim/nav/connectivity.h"
#include "sim/tasks/r2r.h"
#include "sim/tasks/task_predictions.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/error_of.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

void expectOneLineNaming(const std::string& message, const fs::path& file) {
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 0) << message;
}

}  // namespace

// nlohmann throws out_of_range, not parse_error, for a number beyond double ("1e999"): it
// escaped readJson as an uncaught exception (fuzz_r2r, fuzz_ndh, fuzz_connectivity,
// fuzz_predictions all found it).
TEST(FuzzRegressions, NumberBeyondDoubleInJsonIsAnError) {
  const fs::path dir = testkit::scratchDir("fuzz_json_overflow");
  sim::R2REntry e;
  e.distance = 9.5, e.scan = "house_000", e.path_id = 7, e.path = {"a", "b"}, e.instructions = {"go"};
  const fs::path r2r = dir / "R2R_train.json";
  sim::writeR2R(r2r, {e});
  ASSERT_EQ(sim::readR2R(r2r).size(), 1u);
  std::string text = readFile(r2r);
  const std::size_t at = text.find("9.5");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 3, "1e999");
  testkit::writeText(r2r, text);
  const std::string m = test::errorOf([&] { sim::readR2R(r2r); });
  expectOneLineNaming(m, r2r);
  EXPECT_NE(m.find("invalid JSON"), std::string::npos) << m;

  const fs::path preds = dir / "predictions.json";
  testkit::writeText(preds, R"([{"instr_id": "7_0", "trajectory": [["a", 0.0, 5e78946438]]}])");
  expectOneLineNaming(test::errorOf([&] { sim::readPredictions(preds); }), preds);
}

// An R2R path_id of 34 digits (fuzz_r2r): nlohmann reads it as a double, whose conversion to
// long long was undefined behaviour; integers beyond +-9.2e18 are errors, as floats or not.
TEST(FuzzRegressions, IntegerBeyondLongLongIsAnError) {
  const fs::path dir = testkit::scratchDir("fuzz_int_overflow");
  sim::R2REntry e;
  e.distance = 9.5, e.scan = "house_000", e.path_id = 4242, e.path = {"a", "b"}, e.instructions = {"go"};
  const fs::path r2r = dir / "R2R_train.json";
  for (const char* id : {"6666666666666666666666666666662131", "18446744073709551615", "-1e30"}) {
    SCOPED_TRACE(id);
    sim::writeR2R(r2r, {e});
    std::string text = readFile(r2r);
    const std::size_t at = text.find("4242");
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, 4, id);
    testkit::writeText(r2r, text);
    const std::string m = test::errorOf([&] { sim::readR2R(r2r); });
    expectOneLineNaming(m, r2r);
    EXPECT_NE(m.find("path_id"), std::string::npos) << m;
  }
  sim::writeR2R(r2r, {e});
  std::string text = readFile(r2r);
  text.replace(text.find("4242"), 4, "4242.0");  // a whole float is still an integer
  testkit::writeText(r2r, text);
  EXPECT_EQ(sim::readR2R(r2r).at(0).path_id, 4242);
}

// Home.xml quotes the attribute it cannot read, and the attribute held a line break
// (fuzz_home_xml): every emnav::Error escapes control characters and stays one line.
TEST(FuzzRegressions, ErrorMessagesQuotingTheInputStayOneLine) {
  const std::string xml = "<?xml version='1.0'?>\n<home version='6400' wallHeight='250;>\n  <level id0'/>\n</home>\n";
  const std::string m = test::errorOf([&] { assets::parseSweetHomeXml(xml, "/tmp/Home.xml"); });
  ASSERT_NE(m, "(no error)");
  EXPECT_EQ(m.rfind("/tmp/Home.xml", 0), 0u) << m;
  EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 0) << m;
  EXPECT_NE(m.find("\\n"), std::string::npos) << m;  // the line break, escaped

  EXPECT_EQ(std::string(Error("f", "a\tb\x01").what()), "f: a\\x09b\\x01");
  const std::string huge = Error("f", std::string(100000, 'x')).what();
  EXPECT_LE(huge.size(), Error::kMaxLength + 3);
  EXPECT_EQ(huge.substr(huge.size() - 3), "...");
}

// assimp's ASCII PLY reader seeks forever when the header has no end_header line
// (fuzz_mesh: a hang); emnav rejects such a file before assimp sees it.
TEST(FuzzRegressions, PlyWithoutEndHeaderIsRejectedBeforeAssimp) {
  const fs::path dir = testkit::scratchDir("fuzz_ply_header");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float32 x\nproperty float32 y\nproperty float32 z\n"
      "element face 6\nproperty list uchar int vertex_indices\n";
  const fs::path bad = dir / "cube.ply";
  testkit::writeText(bad, header + "4 0 1 2 3\n4 7 6 5 4\n");
  const std::string m = test::errorOf([&] { assets::loadScene(bad); });
  expectOneLineNaming(m, bad);
  EXPECT_NE(m.find("end_header"), std::string::npos) << m;

  // The same cube with its end_header loads.
  std::string body;
  for (int i = 0; i < 8; ++i)
    body += std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
  body += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  const fs::path good = dir / "good.ply";
  testkit::writeText(good, header + "end_header\n" + body);
  EXPECT_EQ(assets::loadScene(good).triangles.size(), 12u);
}

// A binary PLY cube with one byte slipped into its vertex data (fuzz_mesh): the face lists
// come out misaligned and assimp's triangulation aborts the process on an ai_assert. The trial
// read in a child process (mesh_precheck.h) turns that into emnav's error.
TEST(FuzzRegressions, PlyThatAbortsAssimpIsAnErrorNotACrash) {
  const fs::path dir = testkit::scratchDir("fuzz_ply_abort");
  const float v[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0}};
  const std::int32_t f[12][3] = {{0, 1, 2}, {0, 2, 3}, {7, 6, 5}, {7, 5, 4}, {0, 4, 5}, {0, 5, 1},
                                 {1, 5, 6}, {1, 6, 2}, {2, 6, 7}, {2, 7, 3}, {3, 7, 4}, {3, 4, 0}};
  std::string body(reinterpret_cast<const char*>(v), sizeof v);  // little-endian, as this machine
  for (const auto& t : f) {
    body += char(3);
    body.append(reinterpret_cast<const char*>(t), sizeof t);
  }
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  const fs::path good = dir / "cube.ply";
  testkit::writeText(good, header + body);
  EXPECT_EQ(assets::loadScene(good).triangles.size(), 12u);

  const fs::path bad = dir / "shifted.ply";
  testkit::writeText(bad, header + body.substr(0, 87) + '[' + body.substr(87));
  const std::string m = test::errorOf([&] { assets::loadScene(bad); });
  expectOneLineNaming(m, bad);
  EXPECT_NE(m.find("assimp crashed reading it"), std::string::npos) << m;
}

// Two viewpoints with one image_id: NavGraph rejected it naming the scan, not the file
// (fuzz_connectivity in the test command's smoke run).
TEST(FuzzRegressions, RepeatedViewpointIdNamesTheFile) {
  const fs::path dir = testkit::scratchDir("fuzz_dup_viewpoint");
  const std::string pose = "[1,0,0,0, 0,1,0,0, 0,0,1,1.5, 0,0,0,1]";
  auto entry = [&](const std::string& id) {
    return R"({"image_id": ")" + id + R"(", "pose": )" + pose +
           R"(, "included": true, "visible": [true, true], "unobstructed": [true, true], "height": 1.5})";
  };
  const fs::path file = dir / "scan_connectivity.json";
  testkit::writeText(file, "[" + entry("a") + ", " + entry("b") + "]");
  EXPECT_EQ(sim::readConnectivity(file).size(), 2);
  testkit::writeText(file, "[" + entry("a") + ", " + entry("a") + "]");
  const std::string m = test::errorOf([&] { sim::readConnectivity(file); });
  expectOneLineNaming(m, file);
  EXPECT_NE(m.find("repeats entry 0"), std::string::npos) << m;
}

// A level's elevationIndex of 6.7e31 was cast to int (undefined behaviour; fuzz_home_xml in the
// test command's smoke run), and an arc wall's arcExtent of 1e30 would have been cut into as
// many segments: both are errors now.
TEST(FuzzRegressions, HomeXmlNumbersOutOfRangeAreErrors) {
  const std::string level = "<level id='l0' name='L' elevation='0' height='250' elevationIndex='6.66667e+31'/>";
  std::string m =
      test::errorOf([&] { assets::parseSweetHomeXml("<home wallHeight='250'>" + level + "</home>", "/t/Home.xml"); });
  EXPECT_EQ(m.rfind("/t/Home.xml", 0), 0u) << m;
  EXPECT_NE(m.find("elevationIndex"), std::string::npos) << m;
  EXPECT_NE(m.find("out of range"), std::string::npos) << m;
  const std::string wall = "<wall id='w' xStart='0' yStart='0' xEnd='100' yEnd='0' thickness='10' arcExtent='1e30'/>";
  m = test::errorOf([&] { assets::parseSweetHomeXml("<home wallHeight='250'>" + wall + "</home>", "/t/Home.xml"); });
  EXPECT_NE(m.find("arcExtent"), std::string::npos) << m;
  // In range, both read.
  EXPECT_NO_THROW(assets::parseSweetHomeXml(
      "<home wallHeight='250'><level id='l0' name='L' elevation='0' height='250' elevationIndex='2'/></home>", "x"));
}

// An unknown model preset in RUN/config.json (or `emnav train --config`) was reported as
// "--preset: expected small or paper", naming the flag, not the file (fuzz_run_config).
TEST(FuzzRegressions, RunConfigUnknownPresetNamesTheFile) {
  const fs::path dir = testkit::scratchDir("fuzz_run_preset");
  const fs::path file = dir / "config.json";
  nlohmann::json j = agent::toJson(agent::RunSpec{});
  EXPECT_NO_THROW(agent::runSpecFromJson(j, file.string()));
  j["train"]["model"]["preset"] = "sm`ll";
  testkit::writeText(file, j.dump());
  const std::string m = test::errorOf([&] { agent::runSpecFromJson(readJson(file), file.string()); });
  expectOneLineNaming(m, file);
  EXPECT_NE(m.find("preset: expected small or paper, got 'sm`ll'"), std::string::npos) << m;
}

// The same for an unknown environment loss (`"env_loss": "agnostitc"`): "--env-loss: expected
// ..." (fuzz_run_config in the test command's smoke run).
TEST(FuzzRegressions, RunConfigUnknownEnvLossNamesTheFile) {
  const fs::path dir = testkit::scratchDir("fuzz_run_env_loss");
  const fs::path file = dir / "config.json";
  nlohmann::json j = agent::toJson(agent::RunSpec{});
  j["train"]["model"]["env_loss"] = "agnostitc";
  testkit::writeText(file, j.dump());
  const std::string m = test::errorOf([&] { agent::runSpecFromJson(readJson(file), file.string()); });
  expectOneLineNaming(m, file);
  EXPECT_NE(m.find("env_loss: expected one of agnostic, aware, none, got 'agnostitc'"), std::string::npos) << m;
}

// A zip entry name of 4,096 bytes or more: minizip fills the 4,096-byte buffer without a
// terminating NUL and ZipArchive read past it (AddressSanitizer, fuzz_checkpoint in the test
// command's smoke run). The zip here is made by hand: one empty stored entry.
TEST(FuzzRegressions, ZipEntryNameLongerThanTheBufferIsAnError) {
  const fs::path dir = testkit::scratchDir("fuzz_zip_name");
  auto le = [](std::string& out, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out += char((v >> (8 * i)) & 0xff);
  };
  auto zipWithName = [&](const std::string& name) {
    std::string z;
    le(z, 0x04034b50, 4), le(z, 20, 2), le(z, 0, 2), le(z, 0, 2), le(z, 0, 2), le(z, 0, 2);  // local header
    le(z, 0, 4), le(z, 0, 4), le(z, 0, 4), le(z, std::uint32_t(name.size()), 2), le(z, 0, 2);
    z += name;
    const std::size_t central = z.size();
    le(z, 0x02014b50, 4), le(z, 20, 2), le(z, 20, 2), le(z, 0, 2), le(z, 0, 2), le(z, 0, 2), le(z, 0, 2);
    le(z, 0, 4), le(z, 0, 4), le(z, 0, 4), le(z, std::uint32_t(name.size()), 2), le(z, 0, 2), le(z, 0, 2);
    le(z, 0, 2), le(z, 0, 2), le(z, 0, 4), le(z, 0, 4);
    z += name;
    const std::size_t central_size = z.size() - central;
    le(z, 0x06054b50, 4), le(z, 0, 2), le(z, 0, 2), le(z, 1, 2), le(z, 1, 2);  // end record
    le(z, std::uint32_t(central_size), 4), le(z, std::uint32_t(central), 4), le(z, 0, 2);
    return z;
  };
  const fs::path ok = dir / "short.zip", bad = dir / "long.zip";
  testkit::writeText(ok, zipWithName("archive/version"));
  EXPECT_EQ(assets::ZipArchive(ok).entries(), std::vector<std::string>{"archive/version"});
  testkit::writeText(bad, zipWithName("archive/" + std::string(5000, 'x')));
  const std::string m = test::errorOf([&] { assets::ZipArchive z(bad); });
  expectOneLineNaming(m, bad);
  EXPECT_NE(m.find("an entry name of 5008 bytes"), std::string::npos) << m;
}
