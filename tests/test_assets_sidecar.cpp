// The semantics sidecar: objects matched by node name or triangle ranges, regions, partial
// sidecars, and errors that name the sidecar file, the entry and the field.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/semantics.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace emnav;
using nlohmann::json;

namespace {

// Two groups: a 4x3 floor (2 triangles) and a 1 m cube "Thing_1" standing on it (12), y-up.
const char* kObj =
    "v 0 0 0\nv 4 0 0\nv 4 0 -3\nv 0 0 -3\n"
    "v 1 0 -1\nv 2 0 -1\nv 2 0 -2\nv 1 0 -2\nv 1 1 -1\nv 2 1 -1\nv 2 1 -2\nv 1 1 -2\n"
    "g Floor_Mesh\nf 1 2 3\nf 1 3 4\n"
    "g Thing_1\nf 5 8 7 6\nf 9 10 11 12\nf 5 6 10 9\nf 6 7 11 10\nf 7 8 12 11\nf 8 5 9 12\n";

std::string sidecarError(const std::filesystem::path& dir, const json& sidecar) {
  testkit::writeText(dir / "m.obj", kObj);
  testkit::writeText(dir / "m.obj.semantics.json", sidecar.dump());
  try {
    assets::loadScene(dir / "m.obj");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const json kRegion = {{"label", "kitchen"}, {"polygon", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}};

}  // namespace

TEST(Sidecar, NodeNamesAndRegionsOnAForeignMesh) {
  const auto dir = testkit::scratchDir("sidecar_nodes");
  testkit::writeText(dir / "m.obj", kObj);
  // Without a sidecar: node names give "floor" and "thing".
  auto plain = assets::loadScene(dir / "m.obj");
  ASSERT_EQ(plain.objects.size(), 2u);
  EXPECT_EQ(plain.categories[std::size_t(plain.objects[0].category)], "floor");
  EXPECT_EQ(plain.categories[std::size_t(plain.objects[1].category)], "thing");
  json sc = {{"version", 1},
             {"objects", {{{"node", "Thing_1"}, {"name", "oven_0"}, {"category", "oven"}}}},
             {"regions",
              {{{"label", "kitchen"},
                {"name", "kitchen_0"},
                {"level", 0},
                {"floor_z", 0.0},
                {"height", 2.5},
                {"polygon", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}}}}};
  testkit::writeText(dir / "m.obj.semantics.json", sc.dump());
  auto s = assets::loadScene(dir / "m.obj");
  // The sidecar names the cube; the floor keeps its node-derived object.
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "oven_0");
  EXPECT_EQ(s.categories[std::size_t(s.objects[0].category)], "oven");
  EXPECT_EQ(s.categories[std::size_t(s.objects[1].category)], "floor");
  // Cube: y-up file, x in [1,2], file z in [-2,-1] -> emnav y in [1,2], height 1.
  EXPECT_NEAR(s.objects[0].bounds.min.y(), 1.0f, 1e-5f);
  EXPECT_NEAR(s.objects[0].bounds.max.z(), 1.0f, 1e-5f);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.regions[0].label, "kitchen");
  EXPECT_NEAR(s.regions[0].area(), 12.0f, 1e-5f);
  EXPECT_EQ(s.objects[0].region, 0);
  for (int r : s.triangle_region) EXPECT_EQ(r, 0);
  // --no-sidecar equivalent.
  assets::ImportOptions o;
  o.load_sidecar = false;
  EXPECT_TRUE(assets::loadScene(dir / "m.obj", o).regions.empty());
}

TEST(Sidecar, TriangleRanges) {
  const auto dir = testkit::scratchDir("sidecar_ranges");
  testkit::writeText(dir / "m.obj", kObj);
  // Triangles in import order: 0-1 floor, 2-13 cube. Split the cube's top (faces 4,5 -> 2 tris).
  json sc = {{"objects",
              {{{"triangles", {{0, 2}}}, {"category", "floor"}},
               {{"triangles", {{2, 4}, {6, 14}}}, {"category", "box"}},
               {{"triangles", {{4, 6}}}, {"category", "lid"}}}}};
  testkit::writeText(dir / "m.obj.semantics.json", sc.dump());
  auto s = assets::loadScene(dir / "m.obj");
  ASSERT_EQ(s.triangleCount(), 14u);
  ASSERT_EQ(s.objects.size(), 3u);
  std::vector<int> expect = {1, 1, 2, 2, 3, 3, 2, 2, 2, 2, 2, 2, 2, 2};
  EXPECT_EQ(s.triangle_object, expect);
  EXPECT_EQ(s.categories[std::size_t(s.objects[2].category)], "lid");
  EXPECT_NEAR(s.objects[2].bounds.min.z(), 1.0f, 1e-5f);  // the lid is the cube's top face
  EXPECT_NEAR(s.objects[2].bounds.max.z(), 1.0f, 1e-5f);
}

TEST(Sidecar, PlyRoundTripUsesRanges) {
  // PLY has no node names: the sidecar's triangle ranges carry the objects.
  const auto dir = testkit::scratchDir("sidecar_ply");
  const auto original = testkit::twoRoomScene();
  assets::saveScene(original, dir / "s.ply");
  const auto s = assets::loadScene(dir / "s.ply");
  ASSERT_EQ(s.objects.size(), original.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(s.objects[i].name, original.objects[i].name);
    EXPECT_LT((s.objects[i].bounds.max - original.objects[i].bounds.max).norm(), 1e-4f) << s.objects[i].name;
  }
}

TEST(Sidecar, WrittenSidecarDescribesTheScene) {
  const auto dir = testkit::scratchDir("sidecar_json");
  const auto original = testkit::twoRoomScene();
  assets::saveScene(original, dir / "s.glb");
  const json j = readJson(dir / "s.glb.semantics.json");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["up"], "y");
  ASSERT_EQ(j["objects"].size(), original.objects.size());
  EXPECT_EQ(j["objects"][3]["category"], "bed");
  EXPECT_EQ(j["objects"][3]["node"], "bed_0");
  EXPECT_EQ(j["objects"][3]["region"], 0);
  ASSERT_EQ(j["regions"].size(), 2u);
  EXPECT_EQ(j["regions"][1]["label"], "dining room");
  EXPECT_NEAR(j["regions"][1]["area"].get<double>(), 12.0, 1e-5);
}

TEST(Sidecar, ErrorsNameFileEntryAndField) {
  const auto dir = testkit::scratchDir("sidecar_errors");
  const std::string file = (dir / "m.obj.semantics.json").string();
  struct Case {
    json sidecar;
    std::string where;
  };
  const std::vector<Case> cases = {
      {{{"objects", {{{"node", "Thing_1"}, {"category", 7}}}}}, "objects[0].category: expected a string"},
      {{{"objects", {{{"node", "Thing_1"}}, {{"node", "Sofa"}}}}}, "objects[1].node: no node named 'Sofa'"},
      {{{"objects", {{{"triangles", {{0, 99}}}}}}}, "objects[0].triangles[0]: range [0,99] beyond the mesh's 14"},
      {{{"objects", {{{"triangles", {{3, 1}}}}}}}, "objects[0].triangles[0]: expected [first, last_exclusive]"},
      {{{"objects", {{{"node", "Thing_1"}, {"id", 5}}}}}, "objects[0].id: expected 1"},
      {{{"objects", {{{"node", "Thing_1"}, {"region", 2}}}}, {"regions", {kRegion}}}, "objects[0].region: index 2"},
      {{{"objects", {{{"category", "x"}}}}}, "objects[0].node: missing"},
      {{{"objects", {{{"node", "Thing_1"}}, {{"triangles", {{2, 3}}}}}}}, "objects[1].triangles: triangle 2 already"},
      {{{"regions", {kRegion, {{"label", "hall"}}}}}, "regions[1].polygon: missing"},
      {{{"regions", {{{"polygon", {{0, 0}, {1, 0}, {1, 1}}}}}}}, "regions[0].label: missing"},
      {{{"regions", {{{"label", "hall"}, {"polygon", {{0, 0}, {1, 0}}}}}}}, "regions[0].polygon: expected a list"},
      {{{"regions", {{{"label", "hall"}, {"polygon", {{0, 0}, {1, "a"}, {1, 1}}}}}}}, "regions[0].polygon[1]"},
      {{{"regions", {{{"label", "hall"}, {"height", -1}, {"polygon", {{0, 0}, {1, 0}, {1, 1}}}}}}},
       "regions[0].height: must be positive"},
      {{{"regions", {{{"label", "hall"}, {"level", 1.5}, {"polygon", {{0, 0}, {1, 0}, {1, 1}}}}}}},
       "regions[0].level: expected an integer"},
      {{{"version", 2}}, "version: unsupported"},
      {{{"up", "x"}}, "up: expected"},
      {json::array({1, 2}), "expected a JSON object"},
  };
  for (const auto& c : cases) {
    const std::string e = sidecarError(dir, c.sidecar);
    EXPECT_EQ(e.rfind(file + ": ", 0), 0u) << "sidecar " << c.sidecar.dump() << " gave: " << e;
    EXPECT_NE(e.find(c.where), std::string::npos) << "sidecar " << c.sidecar.dump() << " gave: " << e;
  }
  // Not JSON at all.
  testkit::writeText(dir / "m.obj.semantics.json", "{\"objects\": [");
  try {
    assets::loadScene(dir / "m.obj");
    ADD_FAILURE() << "no error for a truncated sidecar";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file + ": invalid JSON"), std::string::npos) << e.what();
  }
  // And through the CLI: exit 1, one line.
  const auto r = testkit::runEmnav("info '" + (dir / "m.obj").string() + "'", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
}
