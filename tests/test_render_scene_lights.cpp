// The light an imported home gets (render/scene_lights.h) on scenes built for each rule, and
// `emnav relight` end to end: every house relit, its other files kept, bad input one line.
#include "assets/importer.h"
#include "assets/scene_builder.h"
#include "render/scene_lights.h"
#include "support/cli_runner.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace emnav;
using assets::Vec3;

namespace {

assets::Region room(const std::string& label, float x0, float y0, float x1, float y1) {
  assets::Region r;
  r.label = label, r.name = label;
  r.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return r;
}

}  // namespace

TEST(SceneLights, WindowsShineIntoTheirRoomLampsLightRoomsNotTerracesOrClosets) {
  assets::SceneBuilder b;
  const int m = b.addMaterial("white", Vec3::Constant(0.8f));
  b.addRegion(room("living room", 0, 0, 5, 4));  // y 0..4
  b.addRegion(room("balcony", 0, -2, 5, 0));     // outside the south wall
  b.addRegion(room("closet", 5, 0, 6, 1.5f));    // 1.5 m²
  b.addRegion(room("bedroom", 0, 4, 5, 8));
  b.box(Vec3(0, 0, 0), Vec3(5, 4, 2.6f), m, b.addObject("walls", "wall"), true);
  // In the west wall (x = 0): the room is east of it, nothing west.
  const int west = b.addObject("window_w", "window");
  b.box(Vec3(-0.05f, 1, 0.9f), Vec3(0.05f, 2.2f, 2.1f), m, west);
  // Between the living room and the bedroom (y = 4): glass between two rooms, no daylight.
  b.box(Vec3(2, 3.95f, 1.0f), Vec3(3, 4.05f, 2.0f), m, b.addObject("window_inner", "window"));
  const assets::Scene s = b.build();
  const render::LightRig rig = render::sceneLights(s);
  ASSERT_EQ(rig.windows.size(), 1u);
  EXPECT_EQ(rig.windows[0].normal, Vec3::UnitX());
  EXPECT_NEAR(rig.windows[0].u.norm(), 1.2f, 1e-5f);
  EXPECT_NEAR(rig.windows[0].v.z(), 1.2f, 1e-5f);
  EXPECT_EQ(rig.emissive_objects.size(), 1u);  // the daylit window glows, the inner glass does not
  ASSERT_EQ(rig.lamps.size(), 2u);             // living room and bedroom
  EXPECT_NEAR(rig.lamps[0].position.x(), 2.5f, 1e-4f);
  EXPECT_NEAR(rig.lamps[0].position.y(), 2.0f, 1e-4f);
  EXPECT_NEAR(rig.lamps[0].position.z(), 2.7f - 0.25f, 1e-4f);  // the region's default 2.7 m height
}

TEST(RelightCli, RelightsEveryHouseKeepsItsFilesAndRefusesBadInput) {
  const auto dir = std::filesystem::temp_directory_path() / ("emnav_test_relight_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto run = [&](const std::string& args) { return testkit::runEmnav(args, dir / "log"); };
  ASSERT_EQ(run("gen-houses --count 2 --seed 4 --out " + (dir / "in").string()).code, 0);
  const auto ok = run("relight --houses " + (dir / "in").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "houses.json"));
  for (const char* h : {"train_000", "train_001"}) {
    const auto lit = dir / "out" / h;
    EXPECT_TRUE(std::filesystem::exists(lit / "house.json")) << h;
    EXPECT_TRUE(std::filesystem::exists(lit / "plan.png")) << h;
    const assets::Scene s = assets::loadScene(lit / "house.glb");
    EXPECT_EQ(s.light.size(), s.positions.size()) << h;
    EXPECT_GT(s.triangleCount(), assets::loadScene(dir / "in" / h / "house.glb").triangleCount()) << h;
  }
  // Relit houses have light already; the output cannot be the input; a folder without houses.
  const auto twice = run("relight --houses " + (dir / "out").string() + " --out " + (dir / "again").string());
  EXPECT_EQ(twice.code, 1);
  EXPECT_NE(twice.err.find("already has baked light"), std::string::npos) << twice.err;
  EXPECT_EQ(twice.err.find('\n'), twice.err.size() - 1) << twice.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "again" / "train_000"));
  const auto same = run("relight --houses " + (dir / "in").string() + " --out " + (dir / "in").string());
  EXPECT_EQ(same.code, 1);
  EXPECT_NE(same.err.find("--out"), std::string::npos) << same.err;
  const auto none = run("relight --houses " + (dir / "nothing").string() + " --out " + (dir / "o2").string());
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("nothing"), std::string::npos) << none.err;
  std::filesystem::remove_all(dir);
}
