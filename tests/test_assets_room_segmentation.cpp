// Rooms segmented from the walkable floor (assets/room_segmentation.h) and scored against true
// rooms (assets/region_match.h): a flat built here, the FZK-Haus with its labels withheld.
#include "assets/core/atomic_file.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/region_match.h"
#include "assets/room_segmentation.h"
#include "assets/sweethome_scene.h"
#include "assets/zip_archive.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

using namespace emnav;
namespace fs = std::filesystem;

TEST(RoomIoU, IsTheSharedAreaOverTheUnion) {
  assets::Region a, b;
  a.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  b.polygon = {{2, 0}, {6, 0}, {6, 3}, {2, 3}};
  EXPECT_NEAR(assets::roomIoU(a, b), 6.0 / 18.0, 0.01);
  EXPECT_NEAR(assets::roomIoU(a, a), 1.0, 1e-6);
  b.floor_z = 3.0f;  // another storey
  EXPECT_EQ(assets::roomIoU(a, b), 0.0f);
}

TEST(RoomSegmentation, SplitsAFlatAtItsDoorways) {
  const assets::Scene s = testkit::threeRoomFlat();
  assets::RoomSegmentationReport rep;
  const auto rooms = assets::segmentRooms(s, {}, &rep);
  ASSERT_EQ(rep.level_z.size(), 1u);
  EXPECT_NEAR(rep.level_z[0], 0.0f, 1e-3f);
  ASSERT_EQ(rooms.size(), 3u);
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    EXPECT_EQ(rooms[i].label, "unknown");
    EXPECT_EQ(rooms[i].name, "room_" + std::to_string(i + 1));
    EXPECT_EQ(rooms[i].id, int(i));
    EXPECT_EQ(rooms[i].level, 0);
  }
  const auto truth = testkit::threeRoomTruth();
  const auto m = assets::matchRooms(truth, rooms);
  for (const auto& r : m) EXPECT_GE(r.iou, 0.9f) << truth[std::size_t(r.truth)].name;
  // Each true room has its own segment; the bed, table and sofa stand inside theirs.
  EXPECT_NE(m[0].best, m[1].best);
  EXPECT_NE(m[1].best, m[2].best);
  EXPECT_NE(m[0].best, m[2].best);
  EXPECT_EQ(assets::shareMatched(m), 1.0f);
}

TEST(RoomSegmentation, OneBoxIsOneRoomAndNoFloorIsNone) {
  const auto box = testkit::greyBoxRoom(assets::Vec3(5, 4, 2.5f));
  const auto rooms = assets::segmentRooms(*box);
  ASSERT_EQ(rooms.size(), 1u);
  assets::Region truth;
  truth.polygon = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  EXPECT_GE(assets::roomIoU(truth, rooms[0]), 0.95f);
  EXPECT_NEAR(rooms[0].height, 2.5f, 0.01f);
  assets::SceneBuilder b;
  b.box(assets::Vec3(0, 0, 0), assets::Vec3(1, 1, 1), b.addMaterial("m", assets::Vec3(1, 1, 1)),
        b.addObject("cube", "box"));
  EXPECT_TRUE(assets::segmentRooms(b.build()).empty());  // 1 m² of top: no level
}

// Two rooms joined by a 1.6 m opening, too wide for the distance rule alone: one segment; with
// a door (two jambs, an object of category door) in the opening, the door marks the rooms'
// edge and they are two, each matching its room.
TEST(RoomSegmentation, ADoorObjectSplitsAWideOpening) {
  using assets::Vec3;
  auto flat = [](bool with_door) {
    assets::SceneBuilder b;
    const int m = b.addMaterial("m", Vec3(0.8f, 0.8f, 0.8f));
    const int wall = b.addObject("wall_0", "wall");
    b.box(Vec3(-0.1f, -0.1f, 0), Vec3(8.1f, 0, 2.5f), m, wall);
    b.box(Vec3(-0.1f, 4, 0), Vec3(8.1f, 4.1f, 2.5f), m, wall);
    b.box(Vec3(-0.1f, 0, 0), Vec3(0, 4, 2.5f), m, wall);
    b.box(Vec3(8, 0, 0), Vec3(8.1f, 4, 2.5f), m, wall);
    b.box(Vec3(3.95f, 0, 0), Vec3(4.05f, 1.2f, 2.5f), m, wall);  // the opening: y 1.2 .. 2.8
    b.box(Vec3(3.95f, 2.8f, 0), Vec3(4.05f, 4, 2.5f), m, wall);
    b.box(Vec3(3.95f, 1.2f, 2.1f), Vec3(4.05f, 2.8f, 2.5f), m, wall);
    if (with_door) {
      const int door = b.addObject("door_0", "door");
      b.box(Vec3(3.95f, 1.2f, 0), Vec3(4.05f, 1.24f, 2.1f), m, door);
      b.box(Vec3(3.95f, 2.76f, 0), Vec3(4.05f, 2.8f, 2.1f), m, door);
    }
    b.quad(Vec3(0, 0, 0), Vec3(8, 0, 0), Vec3(8, 4, 0), Vec3(0, 4, 0), m, b.addObject("floor_0", "floor"));
    return b.build();
  };
  EXPECT_EQ(assets::segmentRooms(flat(false)).size(), 1u);
  const auto rooms = assets::segmentRooms(flat(true));
  ASSERT_EQ(rooms.size(), 2u);
  assets::Region a, b;
  a.polygon = {{0, 0}, {3.95f, 0}, {3.95f, 4}, {0, 4}};
  b.polygon = {{4.05f, 0}, {8, 0}, {8, 4}, {4.05f, 4}};
  const auto m = assets::matchRooms({a, b}, rooms);
  EXPECT_GE(m[0].iou, 0.9f);
  EXPECT_GE(m[1].iou, 0.9f);
  EXPECT_NE(m[0].best, m[1].best);
  assets::RoomSegmentationConfig no_doors;
  no_doors.doors_split = false;
  EXPECT_EQ(assets::segmentRooms(flat(true), no_doors).size(), 1u);
}

namespace {

const fs::path kFzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

// The FZK-Haus with its 7 IfcSpaces withheld. Its office, bathroom and bedroom have walls and
// doors and are found; its upper floor (one room under the roof) too. Its hallway, kitchen and
// living room are one open space with no wall between them: one segment, which matches none
// of the three. Figures measured when the method was chosen, with a margin.
TEST(RoomSegmentation, FzkHausWithItsLabelsWithheld) {
  if (!fs::exists(kFzk)) GTEST_SKIP() << "no " << kFzk << " (Debian's assimp-testmodels)";
  assets::ImportOptions io;
  io.log_warnings = false;
  const assets::Scene s = assets::loadScene(kFzk, io);
  ASSERT_EQ(s.regions.size(), 7u);
  assets::RoomSegmentationReport rep;
  const auto rooms = assets::segmentRooms(s, {}, &rep);
  ASSERT_EQ(rep.level_z.size(), 2u);
  EXPECT_EQ(rooms.size(), 5u);
  EXPECT_EQ(rep.open_dropped, 1);  // the ground slab around the house
  const auto m = assets::matchRooms(s.regions, rooms);
  const std::map<std::string, float> measured = {{"Buero", 0.961f},   {"Bad", 0.981f},  {"Schlafzimmer", 0.972f},
                                                 {"Galerie", 0.777f}, {"Flur", 0.204f}, {"Wohnen", 0.539f},
                                                 {"Küche", 0.237f}};
  for (const auto& r : m) {
    const std::string& name = s.regions[std::size_t(r.truth)].name;
    ASSERT_TRUE(measured.count(name)) << name;
    EXPECT_NEAR(r.iou, measured.at(name), 0.03f) << name;
  }
  EXPECT_NEAR(assets::shareMatched(m), 4.0f / 7.0f, 1e-4f);
  // The open space is one segment, the best match of all three rooms.
  EXPECT_EQ(m[0].best, m[1].best);
  EXPECT_EQ(m[0].best, m[5].best);
}

// Two of Sweet Home 3D's example homes (in Debian's jar) with their room polygons withheld: a
// one-bedroom flat is found whole; in the four-bedroom house the corridor, open to the living
// room, and the bedroom behind it are not, nor the terrace (open ground). Measured, with a margin.
TEST(RoomSegmentation, SweetHomeExamplesWithTheirRoomsWithheld) {
  const fs::path jar = "/usr/share/sweethome3d/sweethome3d.jar";
  if (!fs::exists(jar)) GTEST_SKIP() << "no " << jar << " (Debian's sweethome3d)";
  const fs::path dir = testkit::scratchDir("segment_sh3d");
  const assets::ZipArchive zip(jar);
  const std::map<std::string, std::map<std::string, float>> measured = {
      {"1BedroomApartmentWithRoundWall", {{"Bedroom", 0.943f}, {"Living room", 0.979f}, {"Bathroom", 0.942f}}},
      {"4BedroomHouse",
       {{"Bathroom", 0.953f},
        {"Terrace", 0.0f},
        {"Bedroom #3", 0.971f},
        {"Bedroom #4", 0.954f},
        {"Bathroom_2", 0.950f},
        {"Corridor", 0.403f},
        {"Living room", 0.825f},
        {"Bedroom #2", 0.551f},
        {"unknown", 0.917f},
        {"Bedroom #1", 0.954f},
        {"Kitchen", 0.930f}}}};
  for (const auto& [home, rooms] : measured) {
    const fs::path xml = dir / (home + ".xml");
    testkit::writeText(xml, zip.read("com/eteks/sweethome3d/io/resources/examples/" + home + ".xml"));
    std::vector<std::string> warnings;
    const assets::Scene s = assets::loadSweetHome(xml, "", &warnings).scene;
    ASSERT_EQ(s.regions.size(), rooms.size()) << home;
    const auto segments = assets::segmentRooms(s);
    if (home == "1BedroomApartmentWithRoundWall") {
      // Three rooms on one level: the walls' tops, level under no ceiling, are no floor of rooms.
      EXPECT_EQ(segments.size(), 3u);
      for (const auto& r : segments) EXPECT_EQ(r.level, 0) << r.name;
    }
    const auto m = assets::matchRooms(s.regions, segments);
    for (const auto& r : m) {
      const std::string& name = s.regions[std::size_t(r.truth)].name;
      ASSERT_TRUE(rooms.count(name)) << home << ": " << name;
      EXPECT_NEAR(r.iou, rooms.at(name), 0.03f) << home << ": " << name;
    }
  }
  fs::remove_all(dir);
}

// A mesh that names no rooms: import segments them, and gen-tasks' instructions and dialogs
// there speak of turns, doors and objects, never of "the unknown", and the stats say so.
TEST(RoomSegmentation, UnlabelledHouseGetsRoomsAndEpisodesThatDoNotNameThem) {
  const fs::path dir = testkit::scratchDir("segment_cli");
  assets::saveScene(testkit::threeRoomFlat(), dir / "flat.glb");
  auto r = testkit::runEmnav("import " + q(dir / "flat.glb") + " --out " + q(dir / "houses" / "flat"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rooms segmented from the walkable floor (the mesh names no rooms): 3 rooms"), std::string::npos)
      << r.out;
  const auto info = readJson(dir / "houses" / "flat" / "house.json");
  EXPECT_EQ(info["segmentation"]["rooms"], 3);
  EXPECT_FALSE(info["segmentation"].contains("matches"));  // nothing withheld, nothing scored
  ASSERT_EQ(info["rooms"].size(), 3u);
  for (const auto& room : info["rooms"]) EXPECT_EQ(room["label"], "unknown");

  // --segment-rooms on a mesh with rooms scores them.
  r = testkit::runEmnav(
      "import " + q(dir / "houses" / "flat" / "house.glb") + " --out " + q(dir / "again" / "flat") + " --segment-rooms",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("100 % of 3 true rooms matched with IoU >= 0.7"), std::string::npos) << r.out;

  r = testkit::runEmnav("gen-tasks --houses " + q(dir / "houses") + " --out " + q(dir / "tasks") +
                            " --vln-per-house 30 --ndh-per-house 4 --min-count 1",
                        dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1 house(s) with unlabelled rooms"), std::string::npos) << r.out;
  const auto stats = readJson(dir / "tasks" / "stats.json");
  EXPECT_EQ(stats["rooms"]["unlabelled_houses"], nlohmann::json::array({"flat"}));
  EXPECT_EQ(stats["rooms"]["labelled_houses"], 0);
  int doors = 0, objects = 0, instructions = 0;
  for (const char* split : {"train", "val_seen"})
    for (const auto& e : readJson(dir / "tasks" / ("R2R_" + std::string(split) + ".json")))
      for (const auto& text : e["instructions"]) {
        const std::string t = text.get<std::string>();
        ++instructions;
        EXPECT_EQ(t.find("unknown"), std::string::npos) << t;
        EXPECT_EQ(t.find("the room_"), std::string::npos) << t;
        doors += t.find("door") != std::string::npos;
        for (const char* o : {"bed", "table", "sofa", "couch"}) objects += t.find(o) != std::string::npos;
      }
  EXPECT_GT(instructions, 30);
  EXPECT_GT(doors, instructions / 10) << doors << " of " << instructions;
  EXPECT_GT(objects, instructions / 4) << objects << " of " << instructions;
  const auto ndh = readJson(dir / "tasks" / "NDH_train.json");
  ASSERT_FALSE(ndh.empty());
  for (const auto& e : ndh)
    for (const auto& turn : e["dialog_history"]) {
      const std::string m = turn["message"].get<std::string>();
      EXPECT_EQ(m.find("unknown"), std::string::npos) << m;
      EXPECT_EQ(m.find("the  "), std::string::npos) << m;
    }
  fs::remove_all(dir);
}
