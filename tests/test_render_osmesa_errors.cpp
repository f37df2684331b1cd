// When OSMesa cannot render (no context of the needed GL version, a view larger than the
// implementation allows), the error is one emnav::Error line that suggests the Embree backend;
// `emnav render` prints it as one line and exits 1. And "auto" picks the backend by size.
#include "assets/core/error.h"
#include "assets/scene_builder.h"
#include "render/backend_choice.h"
#include "render/osmesa_renderer.h"

#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace emnav;
using assets::Vec3;

namespace {

assets::ScenePtr box() { return testkit::greyBoxRoom(Vec3(2, 2, 2)); }

void expectOneLineSuggestingEmbree(const std::string& msg) {
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find("osmesa"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--renderer embree"), std::string::npos) << msg;
}

}  // namespace

TEST(OsmesaErrors, AbsurdViewSizeIsOneLine) {
  auto r = render::makeOsmesaRenderer(box(), 1);
  render::Frame f;
  try {
    r->render({Vec3(1, 1, 1), 0, 0}, {100000, 100000, 1.0f}, {}, f);
    FAIL() << "a 100000x100000 view rendered";
  } catch (const Error& e) {
    expectOneLineSuggestingEmbree(e.what());
    EXPECT_NE(std::string(e.what()).find("100000x100000"), std::string::npos) << e.what();
  }
  // The renderer still works afterwards.
  r->render({Vec3(1, 1, 1), 0, 0}, {32, 24, 1.0f}, {}, f);
  EXPECT_NEAR(f.depth.at(16, 12), 1.0f, 0.05f);
}

TEST(OsmesaErrors, UnsupportedGlVersionIsOneLine) {
  // EMNAV_OSMESA_GL_VERSION asks OSMesa for a core profile no Mesa offers: context creation
  // really fails (the same path as a Mesa without GL 4.5 core).
  ASSERT_EQ(setenv("EMNAV_OSMESA_GL_VERSION", "9.9", 1), 0);
  try {
    auto r = render::makeOsmesaRenderer(box(), 1);
    unsetenv("EMNAV_OSMESA_GL_VERSION");
    FAIL() << "OSMesa made a GL 9.9 context";
  } catch (const Error& e) {
    unsetenv("EMNAV_OSMESA_GL_VERSION");
    expectOneLineSuggestingEmbree(e.what());
    EXPECT_NE(std::string(e.what()).find("9.9"), std::string::npos) << e.what();
  }
  // And with the default version it works in the same process.
  EXPECT_EQ(render::makeOsmesaRenderer(box(), 1)->name(), "osmesa");
}

TEST(OsmesaErrors, MakeRendererSelectsOsmesa) {
  render::RendererConfig cfg;
  cfg.backend = "osmesa";
  cfg.threads = 1;
  auto r = render::makeRenderer(box(), cfg);
  EXPECT_EQ(r->name(), "osmesa");
  cfg.backend = "vulkan";
  EXPECT_THROW(render::makeRenderer(box(), cfg), Error);
}

TEST(OsmesaErrors, AutoBackendResolvesBySize) {
  // From the bench table in backend_choice.h: Embree at every measured size.
  EXPECT_EQ(render::resolveBackend("auto", 64, 48), "embree");
  EXPECT_EQ(render::resolveBackend("auto", 320, 240), "embree");
  EXPECT_EQ(render::resolveBackend("auto", 640, 480), "embree");
  EXPECT_EQ(render::resolveBackend("embree", 640, 480), "embree");
  EXPECT_EQ(render::resolveBackend("osmesa", 64, 48), "osmesa");
}

TEST(OsmesaErrors, CommandLineSaysOneLineAndExits1) {
  if (!std::filesystem::exists(EMNAV_BINARY)) GTEST_SKIP() << "no emnav binary at " << EMNAV_BINARY;
  const auto dir = std::filesystem::temp_directory_path() / ("emnav_osmesa_err_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "tri.obj");
    obj << "v 0 2 0\nv 1 2 0\nv 0 2 1\nf 1 2 3\n";
  }
  const testkit::RunResult r =
      testkit::runEmnav("render --scene " + (dir / "tri.obj").string() +
                            " --up z --position 0,0,0.5 --size 64x48 --renderer osmesa --out " + (dir / "out").string(),
                        dir, "EMNAV_OSMESA_GL_VERSION=9.9 ");
  const std::string& err = r.err;
  std::filesystem::remove_all(dir);
  ASSERT_NE(r.code, -1);
  EXPECT_EQ(r.code, 1) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("--renderer embree"), std::string::npos) << err;
}
