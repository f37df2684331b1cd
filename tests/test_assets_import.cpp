// `emnav import`: a mesh becomes a house folder that the rest of the pipeline takes, on a mesh
// written here and on the FZK-Haus (a real IFC house, Debian's assimp-testmodels).
#include "assets/core/atomic_file.h"
#include "assets/importer.h"
#include "render/image_io.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

const fs::path kFzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST(ImportCommand, WritesAHouseFolderAndMergesHousesJson) {
  const fs::path dir = testkit::scratchDir("import_cli");
  testkit::writeText(dir / "flat.obj", testkit::kRoomNodesObj);
  const fs::path houses = dir / "houses";
  auto r =
      testkit::runEmnav("import " + q(dir / "flat.obj") + " --out " + q(houses / "flat") + " --split val_unseen", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"house.glb", "house.glb.semantics.json", "house.json", "plan.png"})
    EXPECT_TRUE(fs::exists(houses / "flat" / f)) << f;
  // The written house keeps the rooms (through its sidecar) in emnav's frame.
  const assets::Scene s = assets::loadScene(houses / "flat" / "house.glb");
  ASSERT_EQ(s.regions.size(), 3u);
  std::set<std::string> labels;
  for (const auto& reg : s.regions) labels.insert(reg.label);
  EXPECT_EQ(labels, (std::set<std::string>{"kitchen", "bedroom", "landing"}));
  EXPECT_EQ(s.regionAt(assets::Vec3(2, 1.5f, 1)), 0);
  const auto info = readJson(houses / "flat" / "house.json");
  EXPECT_EQ(info["rooms"].size(), 3u);
  EXPECT_EQ(info["levels"], 2);
  // Imported homes are graphed denser than generated ones, for a shoulder-wide body (a 0.60 m
  // door passes with its frame and open leaf; sim/nav/house_graph_settings.h).
  EXPECT_EQ(info["graph_settings"],
            nlohmann::json({{"cover_ratio", 0.44}, {"passage_spots", true}, {"agent", {{"radius", 0.23}}}}));
  // plan.png: 48 px/m over the footprint grown by 0.3 m, 12 px margin; the 24 m^2 of ground
  // floor are drawn (the gallery 3 m up is above the cut), little else.
  const auto plan = render::readPngRGB(houses / "flat" / "plan.png");
  EXPECT_EQ(plan.width, int(std::ceil((9 + 0.6f) * 48 + 24))) << plan.width;
  int drawn = 0;
  for (std::size_t i = 0; i < plan.data.size(); i += 3) drawn += plan.data[i] < 250;
  EXPECT_GT(drawn, int(0.95 * 24 * 48 * 48));
  EXPECT_LT(drawn, int(1.15 * 24 * 48 * 48));
  // plan_1.png: the gallery's storey alone (its 3 m^2, not the ground floor below it).
  ASSERT_EQ(info["plan"]["storeys"].size(), 2u);
  EXPECT_EQ(info["plan"]["storeys"][1]["file"], "plan_1.png");
  const auto upper = render::readPngRGB(houses / "flat" / "plan_1.png");
  drawn = 0;
  for (std::size_t i = 0; i < upper.data.size(); i += 3) drawn += upper.data[i] < 250;
  EXPECT_GT(drawn, int(0.8 * 3 * 48 * 48));
  EXPECT_LT(drawn, int(1.3 * 3 * 48 * 48));

  // A second house joins the index; the same name again needs --force and replaces it.
  testkit::writeText(dir / "flat2.obj", testkit::kRoomNodesObj);
  ASSERT_EQ(testkit::runEmnav("import " + q(dir / "flat2.obj") + " --out " + q(houses / "other"), dir).code, 0);
  r = testkit::runEmnav("import " + q(dir / "flat2.obj") + " --out " + q(houses / "flat"), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  ASSERT_EQ(testkit::runEmnav(
                "import " + q(dir / "flat2.obj") + " --out " + q(houses / "flat") + " --force --split test", dir)
                .code,
            0);
  const auto index = readJson(houses / "houses.json");
  ASSERT_EQ(index["houses"].size(), 2u);
  EXPECT_EQ(index["splits"]["test"], nlohmann::json::array({"flat"}));
  EXPECT_EQ(index["splits"]["train"], nlohmann::json::array({"other"}));
  EXPECT_TRUE(index["splits"]["val_unseen"].empty());

  // gen-houses into the same folder keeps the imported houses beside the generated ones.
  ASSERT_EQ(testkit::runEmnav("gen-houses --count 3 --seed 2 --out " + q(houses), dir).code, 0);
  const auto both = readJson(houses / "houses.json");
  std::set<std::string> names;
  for (const auto& h : both["houses"]) names.insert(h["name"].get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"flat", "other", "train_000", "val_unseen_000", "test_000"}));
  EXPECT_EQ(both["splits"]["test"].size() + both["splits"]["train"].size() + both["splits"]["val_unseen"].size(), 5u);
  fs::remove_all(dir);
}

TEST(ImportCommand, RegionsFileGivesTheRooms) {
  const fs::path dir = testkit::scratchDir("import_regions");
  testkit::writeText(dir / "flat.obj", testkit::kRoomNodesObj);
  testkit::writeText(dir / "rooms.json", R"({"regions": [
      {"label": "office", "name": "study", "polygon": [[0, 0], [9, 0], [9, 4], [0, 4]]}]})");
  auto r = testkit::runEmnav(
      "import " + q(dir / "flat.obj") + " --regions " + q(dir / "rooms.json") + " --out " + q(dir / "h" / "flat"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const assets::Scene s = assets::loadScene(dir / "h" / "flat" / "house.glb");
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.regions[0].label, "office");
  EXPECT_EQ(s.regions[0].name, "study");
  EXPECT_EQ(s.regionAt(assets::Vec3(6, 1, 1)), 0);
  // A polygon of two points: one line naming the file and the entry; nothing written.
  testkit::writeText(dir / "bad.json", R"({"regions": [{"label": "office", "polygon": [[0, 0], [1, 0]]}]})");
  r = testkit::runEmnav(
      "import " + q(dir / "flat.obj") + " --regions " + q(dir / "bad.json") + " --out " + q(dir / "h" / "bad"), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.json: regions[0].polygon"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "h" / "bad"));
  fs::remove_all(dir);
}

TEST(ImportCommand, BadInputIsOneLineAndWritesNothing) {
  const fs::path dir = testkit::scratchDir("import_bad");
  auto r = testkit::runEmnav("import " + q(dir / "missing.obj") + " --out " + q(dir / "h" / "x"), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "h"));
  testkit::writeText(dir / "junk.obj", "this is not a mesh\n");
  r = testkit::runEmnav("import " + q(dir / "junk.obj") + " --out " + q(dir / "h" / "x"), dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "h"));
  EXPECT_EQ(
      testkit::runEmnav("import " + q(dir / "junk.obj") + " --out " + q(dir / "h" / "x") + " --split dev", dir).code,
      2);
  fs::remove_all(dir);
}

// The FZK-Haus end to end as far as episodes: import (its 7 rooms), graph and gen-tasks take
// the folder unchanged, and the instructions name its rooms.
TEST(ImportCommand, FzkHausGivesEpisodesThatNameItsRooms) {
  if (!fs::exists(kFzk)) GTEST_SKIP() << "no " << kFzk << " (Debian's assimp-testmodels)";
  const fs::path dir = testkit::scratchDir("import_fzk");
  const fs::path houses = dir / "houses";
  auto r = testkit::runEmnav("import " + q(kFzk) + " --out " + q(houses / "fzk"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("7 rooms on 2 level(s)"), std::string::npos) << r.out;
  r = testkit::runEmnav("graph --scene " + q(houses / "fzk" / "house.glb") + " --out " + q(dir / "graphs"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "graphs" / "fzk_connectivity.json"));  // named after its folder
  EXPECT_NE(r.out.find("rooms covered 7/7"), std::string::npos) << r.out;
  r = testkit::runEmnav("gen-tasks --houses " + q(houses) + " --out " + q(dir / "tasks"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto vln = readJson(dir / "tasks" / "R2R_train.json");
  ASSERT_GT(vln.size(), 5u);
  int naming = 0;
  for (const auto& e : vln)
    for (const auto& text : e["instructions"]) {
      const std::string t = text.get<std::string>();
      // The building's own parts are no landmarks (sim::isLandmarkCategory).
      for (const char* part : {" slab", " beam", " covering", " member", " opening"})
        EXPECT_EQ(t.find(part), std::string::npos) << t;
      for (const char* room : {"hallway", "kitchen", "bedroom", "bathroom", "office", "living room", "landing"})
        naming += t.find(room) != std::string::npos;
    }
  EXPECT_GT(naming, 5);
  fs::remove_all(dir);
}

// A mesh with no floor: import warns (and still writes the folder: a user may fix the up axis
// later), graph fails with the reason in one line and writes no graph.
TEST(ImportCommand, NoFloorWarnsAndGraphSaysWhy) {
  const fs::path dir = testkit::scratchDir("import_nofloor");
  testkit::writeText(dir / "wall.obj", "o wall\nv 0 0 0\nv 4 0 0\nv 4 2.5 0\nv 0 2.5 0\nf 1 2 3 4\n");
  auto r = testkit::runEmnav("import " + q(dir / "wall.obj") + " --out " + q(dir / "houses" / "wall"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wall.obj: no upward-facing surface, so no floor to stand on"), std::string::npos) << r.err;
  r = testkit::runEmnav("graph --scene " + q(dir / "houses" / "wall" / "house.glb") + " --out " + q(dir / "graphs"),
                        dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no walkable floor found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no upward surface"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "graphs" / "wall_connectivity.json"));
}
