// Written houses: byte-identical files for the same seed, the semantics sidecar (regions,
// objects with colours) readable through the importer, the region under a camera is the room
// the camera is in (from the sidecar JSON and from a rendered nadir view), colour names match
// what the renderer shows, and the `emnav gen-houses` command (splits, independence of
// --count, errors).
#include "assets/core/atomic_file.h"
#include "assets/importer.h"
#include "assets/semantics.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "scenes/house_generator.h"

#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("emnav_test_houses_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

std::map<std::string, std::string> filesOf(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return out;
}

scenes::House house(int i) {
  scenes::HouseParams p;
  p.seed = scenes::houseSeed(99, i);
  return scenes::generateHouse(p);
}

// Region containing (x, y, z) according to the sidecar's polygons and heights.
int sidecarRegionAt(const nlohmann::json& sem, float x, float y, float z) {
  for (const auto& r : sem["regions"]) {
    const float fz = r["floor_z"], hz = r["height"];
    if (z < fz || z > fz + hz) continue;
    const auto& poly = r["polygon"];
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      const float xi = poly[i][0], yi = poly[i][1], xj = poly[j][0], yj = poly[j][1];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    if (in) return r["id"];
  }
  return -1;
}

}  // namespace

TEST(HouseOutput, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = tempDir("a"), b = tempDir("b");
  scenes::writeHouse(house(3), a);
  scenes::writeHouse(house(3), b);
  const auto fa = filesOf(a), fb = filesOf(b);
  ASSERT_EQ(fa.size(), 4u);  // house.glb, its sidecar, plan.png, house.json
  for (const char* f : {"house.glb", "house.glb.semantics.json", "plan.png", "house.json"})
    ASSERT_TRUE(fa.count(f)) << f;
  for (const auto& [name, bytes] : fa) {
    ASSERT_TRUE(fb.count(name)) << name;
    EXPECT_EQ(bytes, fb.at(name)) << name << " differs between two runs with the same seed";
  }
  // A different seed is a different house.
  const fs::path c = tempDir("c");
  scenes::writeHouse(house(4), c, /*mesh=*/false);
  EXPECT_NE(readFile(c / "house.json"), fa.at("house.json"));
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(HouseOutput, SidecarCarriesRegionsObjectsAndColours) {
  const scenes::House h = house(5);
  const fs::path dir = tempDir("sidecar");
  scenes::writeHouse(h, dir);
  const nlohmann::json sem = readJson(dir / "house.glb.semantics.json");
  ASSERT_EQ(sem["regions"].size(), h.plan.rooms.size());
  for (const auto& r : h.plan.rooms) {
    const auto& e = sem["regions"][std::size_t(r.index)];
    EXPECT_EQ(e["label"], r.label);
    EXPECT_EQ(e["name"], r.name);
    EXPECT_EQ(e["level"], 0);
    EXPECT_EQ(e["polygon"].size(), 4u);
  }
  ASSERT_EQ(sem["objects"].size(), h.scene.objects.size());
  std::set<std::string> furniture;
  for (const auto& it : h.furniture) furniture.insert(it.category);
  int coloured = 0;
  for (const auto& o : sem["objects"]) {
    ASSERT_TRUE(o.contains("color"));
    ASSERT_TRUE(o.contains("bbox"));
    const int region = o["region"];
    EXPECT_GE(region, 0);
    EXPECT_LT(region, int(h.plan.rooms.size()));
    if (furniture.count(o["category"].get<std::string>())) coloured += !o["color"].get<std::string>().empty();
  }
  EXPECT_EQ(coloured, int(h.furniture.size()));
  // The importer reads the GLB back with the same rooms and objects.
  const assets::Scene back = assets::loadScene(dir / "house.glb");
  EXPECT_EQ(back.regions.size(), h.scene.regions.size());
  EXPECT_EQ(back.objects.size(), h.scene.objects.size());
  EXPECT_EQ(back.triangleCount(), h.scene.triangleCount());
  for (std::size_t i = 0; i < back.regions.size(); ++i) EXPECT_EQ(back.regions[i].label, h.scene.regions[i].label);
  const auto info = readJson(dir / "house.json");
  EXPECT_EQ(info["seed"].get<std::uint64_t>(), h.params.seed);
  EXPECT_EQ(info["rooms"].size(), h.plan.rooms.size());
  EXPECT_EQ(info["furniture"].size(), h.furniture.size());
  fs::remove_all(dir);
}

TEST(HouseOutput, RegionUnderTheCameraIsTheRoomItIsIn) {
  int checked = 0;
  for (int i = 0; i < 12; ++i) {
    scenes::House h = house(i);
    const nlohmann::json sem = scenes::houseSemantics(h);
    auto scene = std::make_shared<const assets::Scene>(h.scene);
    auto r = render::makeRenderer(scene, {"embree", 1});
    const render::Intrinsics k{9, 9, float(M_PI) / 6.0f};
    for (const auto& room : h.plan.rooms) {
      // The view point, and points spread over the room's free floor (inside the interior).
      std::vector<assets::Vec3> cams = {h.views[std::size_t(room.index)].position};
      const auto& in = room.interior;
      for (float fx : {0.15f, 0.5f, 0.85f})
        for (float fy : {0.15f, 0.85f}) cams.emplace_back(in.x0 + fx * in.width(), in.y0 + fy * in.height(), 1.4f);
      for (const auto& c : cams) {
        const int from_sidecar = sidecarRegionAt(sem, c.x(), c.y(), c.z());
        EXPECT_EQ(from_sidecar, room.index) << "seed " << h.params.seed << " " << room.name;
        EXPECT_EQ(sem["regions"][std::size_t(from_sidecar < 0 ? 0 : from_sidecar)]["label"], room.label);
        EXPECT_EQ(scene->regionAt(c), room.index);
        render::Frame f;
        r->render({c, 0.0f, -float(M_PI) / 2.0f}, k, {}, f);  // straight down
        EXPECT_EQ(f.region.at(4, 4), room.index) << "seed " << h.params.seed << " " << room.name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(HouseOutput, ColourNamesMatchTheRenderedMaterials) {
  // Materials are named "<colour>_<rgb>_t<texture>": count, per object, which colour covers
  // most of its pixels in the room views; it should be the object's colour name.
  int agree = 0, total = 0;
  for (int i = 0; i < 8; ++i) {
    scenes::House h = house(i);
    auto scene = std::make_shared<const assets::Scene>(h.scene);
    auto r = render::makeRenderer(scene, {"embree", 1});
    const render::Intrinsics k{160, 120, float(M_PI) / 3.0f};
    std::map<int, std::map<std::string, int>> pixels;
    for (const auto& v : h.views)
      for (float dh : {0.0f, 1.57f, 3.14f, 4.71f}) {
        render::Frame f;
        r->render({v.position, v.heading + dh, -0.3f}, k, {}, f);
        for (int y = 0; y < k.height; ++y)
          for (int x = 0; x < k.width; ++x) {
            const int tri = f.triangle.at(x, y) - 1, obj = f.object.at(x, y);
            if (tri < 0 || obj <= 0) continue;
            const std::string& m = scene->materials[std::size_t(scene->triangle_material[std::size_t(tri)])].name;
            ++pixels[obj][m.substr(0, m.find('_'))];
          }
      }
    for (std::size_t j = 0; j < h.furniture.size(); ++j) {
      const int obj = h.furniture_object[j];
      const auto& counts = pixels[obj];
      int n = 0, best = 0;
      std::string top;
      for (const auto& [c, m] : counts) {
        n += m;
        if (m > best) best = m, top = c;
      }
      if (n < 400) continue;  // too small or hidden in these views
      ++total;
      agree += top == h.object_color[std::size_t(obj - 1)];
    }
  }
  ASSERT_GT(total, 50);
  EXPECT_GT(double(agree) / total, 0.85) << agree << " of " << total;
}

// Splits that cannot leak: asking for more houses of one split only adds houses to it. Every house of
// the smaller run is in the larger one, in the same split, byte for byte; the new ones are new.
TEST(GenHousesCommand, AddingHousesToASplitNeverMovesOrChangesOne) {
  const fs::path a = tempDir("split_a"), b = tempDir("split_b");
  ASSERT_EQ(testkit::runEmnav("gen-houses --train 2 --val-unseen 1 --test 1 --seed 9 --min-rooms 4 --max-rooms 6 "
                              "--out " +
                              a.string())
                .code,
            0);
  ASSERT_EQ(testkit::runEmnav("gen-houses --train 3 --val-unseen 2 --test 2 --seed 9 --min-rooms 4 --max-rooms 6 "
                              "--out " +
                              b.string())
                .code,
            0);
  const auto small = readJson(a / "houses.json"), large = readJson(b / "houses.json");
  std::map<std::string, std::string> split_of;
  for (const auto& e : large["houses"]) split_of[e["name"].get<std::string>()] = e["split"].get<std::string>();
  ASSERT_EQ(split_of.size(), 7u);
  for (const auto& e : small["houses"]) {
    const std::string name = e["name"].get<std::string>();
    ASSERT_TRUE(split_of.count(name)) << name;
    EXPECT_EQ(split_of[name], e["split"].get<std::string>()) << name;
    EXPECT_EQ(filesOf(a / name), filesOf(b / name)) << name;
  }
  // The added houses differ from every house of the smaller run.
  std::set<std::string> old_meshes;
  for (const auto& e : small["houses"]) old_meshes.insert(readFile(a / e["name"].get<std::string>() / "house.glb"));
  for (const char* name : {"train_002", "val_unseen_001", "test_001"})
    EXPECT_FALSE(old_meshes.count(readFile(b / name / "house.glb"))) << name;
  // Per-split counts and --count exclude each other.
  EXPECT_EQ(testkit::runEmnav("gen-houses --count 3 --train 2 --out " + a.string()).code, 2);
  for (const auto& d : {a, b}) fs::remove_all(d);
}

TEST(GenHousesCommand, WritesHousesWithSplitsIndependentOfCount) {
  const fs::path a = tempDir("cli_a"), b = tempDir("cli_b");
  ASSERT_EQ(testkit::runEmnav("gen-houses --count 3 --seed 5 --threads 2 --out " + a.string()).code, 0);
  ASSERT_EQ(testkit::runEmnav("gen-houses --count 4 --seed 5 --threads 1 --out " + b.string()).code, 0);
  const auto index = readJson(a / "houses.json");
  ASSERT_EQ(index["houses"].size(), 3u);
  for (const char* s : {"train", "val_unseen", "test"}) EXPECT_EQ(index["splits"][s].size(), 1u) << s;
  for (const auto& e : index["houses"]) {
    const fs::path d = a / e["dir"].get<std::string>();
    for (const char* f : {"house.glb", "house.glb.semantics.json", "plan.png", "house.json"})
      EXPECT_TRUE(fs::exists(d / f)) << d / f;
    // House i is the same whatever --count and --threads were.
    EXPECT_EQ(filesOf(d), filesOf(b / e["dir"].get<std::string>())) << e["dir"];
  }
  EXPECT_TRUE(fs::exists(a / "config.json"));
  const auto big = readJson(b / "houses.json");
  EXPECT_EQ(big["splits"]["train"].size() + big["splits"]["val_unseen"].size() + big["splits"]["test"].size(), 4u);
  // Names say the split: house i of split s is s_i.
  for (const auto& e : index["houses"])
    EXPECT_EQ(e["name"].get<std::string>(), e["split"].get<std::string>() + "_000") << e;
  // Bad input: exit 1 with a message; bad usage: exit 2.
  const fs::path c = tempDir("cli_c");
  EXPECT_EQ(testkit::runEmnav("gen-houses --count 2 --min-rooms 9 --max-rooms 6 --out " + c.string()).code, 1);
  EXPECT_EQ(testkit::runEmnav("gen-houses --count 0 --out " + c.string()).code, 2);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(HouseOutput, TwoFloorHouseIsDeterministicAndDescribesItsStairs) {
  scenes::HouseParams p;
  p.seed = scenes::houseSeed(99, 1);
  p.plan.floors = 2;
  const fs::path a = tempDir("two_a"), b = tempDir("two_b"), c = tempDir("two_c");
  scenes::writeHouse(scenes::generateHouse(p), a);
  scenes::writeHouse(scenes::generateHouse(p), b);
  const auto fa = filesOf(a), fb = filesOf(b);
  ASSERT_EQ(fa.size(), 4u);
  for (const auto& [name, bytes] : fa) EXPECT_EQ(bytes, fb.at(name)) << name << " differs between two runs";
  const auto info = nlohmann::json::parse(fa.at("house.json"));
  EXPECT_EQ(info["levels"], 2);
  ASSERT_EQ(info["stairs"].size(), 1u);
  const auto& st = info["stairs"][0];
  EXPECT_LE(st["riser"].get<float>(), 0.19f);
  EXPECT_GE(st["tread"].get<float>(), 0.26f);
  EXPECT_GE(st["width"].get<float>(), 1.0f);
  EXPECT_NEAR(st["risers"].get<int>() * st["riser"].get<float>(), info["storey_height"].get<float>(), 1e-4f);
  const auto sem = nlohmann::json::parse(fa.at("house.glb.semantics.json"));
  std::set<int> levels;
  int stairs = 0;
  for (const auto& r : sem["regions"]) levels.insert(r["level"].get<int>()), stairs += r["label"] == "stairs";
  EXPECT_EQ(levels, (std::set<int>{0, 1}));
  EXPECT_EQ(stairs, 1);
  // The plan shows both floors side by side: about twice as wide as a one-floor plan of
  // the same footprint would be.
  const auto img = render::readPngRGB(a / "plan.png");
  const float w = info["footprint"][2], d = info["footprint"][3];
  EXPECT_GT(float(img.width) / float(img.height), 1.6f * w / (d + 1.0f));
  // A one-floor house of the same seed is a different house (and has no stairs entry).
  p.plan.floors = 1;
  scenes::writeHouse(scenes::generateHouse(p), c, /*mesh=*/false);
  EXPECT_FALSE(readJson(c / "house.json").contains("stairs"));
  for (const auto& dir : {a, b, c}) fs::remove_all(dir);
}

TEST(GenHousesCommand, TwoFloorsAndBadFloorCount) {
  const fs::path a = tempDir("cli_two"), c = tempDir("cli_two_bad");
  ASSERT_EQ(testkit::runEmnav("gen-houses --count 2 --seed 3 --floors 2 --out " + a.string()).code, 0);
  for (const char* h : {"train_000", "train_001"}) {
    const auto info = readJson(a / h / "house.json");
    EXPECT_EQ(info["levels"], 2) << h;
    EXPECT_EQ(info["params"]["floors"], 2) << h;
  }
  EXPECT_EQ(testkit::runEmnav("gen-houses --count 1 --floors 3 --out " + c.string()).code, 2);
  EXPECT_FALSE(fs::exists(c / "train_000"));
  for (const auto& d : {a, c}) fs::remove_all(d);
}

// `--furniture catalog` without a catalog: one line saying what to install, exit 1, no house.
TEST(GenHousesCommand, CatalogFurnitureWithoutACatalogSaysWhatToInstall) {
  const fs::path a = tempDir("cli_no_catalog"), logs = tempDir("cli_no_catalog_logs");
  const auto r = testkit::runEmnav("gen-houses --count 1 --generator homes --furniture catalog --out " + a.string(),
                                   logs, "EMNAV_FURNITURE_CATALOGS= ");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("apt-get install sweethome3d sweethome3d-furniture"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(a / "train_000"));
  for (const auto& d : {a, logs}) fs::remove_all(d);
}
