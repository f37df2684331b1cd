// `emnav render` end to end: bad input exits 1 (bad usage 2) with one line naming the problem
// and writes nothing; a good run writes the documented files with the right values.
#include "render/image_io.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int code = -1;
  std::string err;
};

fs::path tmp() {
  static const fs::path d = fs::temp_directory_path() / ("emnav_test_render_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

CliRun runEmnav(const std::string& args) {
  const fs::path err = tmp() / "stderr.txt";
  const std::string cmd = std::string(EMNAV_BINARY) + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

const std::string kScene = std::string(EMNAV_SOURCE_DIR) + "/scenes/example/two_rooms.glb";

}  // namespace

TEST(RenderCli, BadInputExitsWithOneLineAndWritesNothing) {
  const fs::path out = tmp() / "never";
  struct Case {
    std::string args, needle;
    int code;
  } cases[] = {
      {"--scene " + (tmp() / "missing.glb").string() + " --position 1,1,1.5", "missing.glb", 1},
      {"--scene " + kScene + " --position 1,1,1.5 --size 12x", "--size", 1},
      {"--scene " + kScene + " --position 1,1,1.5 --size 0x480", "--size", 1},
      {"--scene " + kScene + " --position 1,2", "--position", 1},
      {"--scene " + kScene + " --position 1,2,nan", "--position", 1},
      {"--scene " + kScene + " --position 1,1,1.5 --outputs rgb,normals", "normals", 1},
      {"--scene " + kScene, "--position", 1},
      {"--position 1,1,1.5", "--scene", 2},
      {"--scene " + kScene + " --position 1,1,1 --up x", "--up", 2},
  };
  for (const auto& c : cases) {
    const CliRun r = runEmnav("render " + c.args + " --out " + out.string());
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.args << "\n" << r.err;
    if (c.code == 1) EXPECT_EQ(lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // A positions file with a bad line names the file and the line.
  const fs::path pos = tmp() / "positions.txt";
  std::ofstream(pos) << "# x y z [heading]\n1 1 1.5\n2 2 oops\n";
  const CliRun r = runEmnav("render --scene " + kScene + " --positions " + pos.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("positions.txt:3"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, WritesThePanoramaFiles) {
  if (!fs::exists(kScene)) GTEST_SKIP() << kScene << " not built yet";
  const fs::path out = tmp() / "ok";
  const fs::path pos = tmp() / "two.txt";
  std::ofstream(pos) << "1.5 1.5 1.5\n1.5 1.5 1.5 90\n";
  const CliRun r = runEmnav("render --scene " + kScene + " --positions " + pos.string() +
                            " --size 32x24 --equirect --equirect-size 64x32 --threads 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"config.json", "poses.json", "semantics.json", "pano_0000/contact_sheet.png", "pano_0000/rgb/view_00.png",
        "pano_0000/rgb/view_35.png", "pano_0000/depth/view_17.png", "pano_0000/semantic/view_05.png",
        "pano_0000/semantic/object_05.png", "pano_0000/semantic/region_05.png", "pano_0000/equirect_rgb.png",
        "pano_0001/rgb.png", "pano_0001/depth.png", "pano_0001/object.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto sheet = emnav::render::readPngRGB(out / "pano_0000/contact_sheet.png");
  EXPECT_EQ(sheet.width, 12 * 32 + 13 * 2);
  EXPECT_EQ(sheet.height, 3 * 24 + 4 * 2);
  // The single view at heading 90 is the panorama's view 15 (horizon, 90 degrees).
  const auto a = emnav::render::readPngGray16(out / "pano_0001/depth.png");
  const auto b = emnav::render::readPngGray16(out / "pano_0000/depth/view_15.png");
  ASSERT_EQ(a.data.size(), b.data.size());
  EXPECT_EQ(a.data, b.data);
  int nonzero = 0;
  for (auto v : a.data) nonzero += v > 0;
  EXPECT_GT(nonzero, int(a.data.size()) * 9 / 10);  // inside a room: nearly every pixel has depth
}
