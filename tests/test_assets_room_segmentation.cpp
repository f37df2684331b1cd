// Rooms segmented from the walkable floor (assets/room_segmentation.h) and scored against true
// rooms (assets/region_match.h): a flat built here, the FZK-Haus with its labels withheld.
#include "assets/core/atomic_file.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/region_match.h"
#include "assets/room_segmentation.h"
#include "assets/sweethome_scene.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/sweethome_examples.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <set>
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

// Two 4 x 4 m spaces side by side (x 0..4 and 4.1..8.1), 2.5 m walls, joined through an
// opening of `opening` metres in the middle wall. `frame` (a category, or "") puts two jambs
// of that category in it; `cover_right` says whether the right space has a ceiling (else it
// is a terrace open to the sky; the left one always has one).
assets::Scene twoSpaces(float opening, const std::string& frame, bool cover_right) {
  using assets::Vec3;
  assets::SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(0.8f, 0.8f, 0.8f));
  const int wall = b.addObject("wall_0", "wall");
  const float lo = 2 - opening / 2, hi = 2 + opening / 2;
  b.box(Vec3(-0.1f, -0.1f, 0), Vec3(4, 0, 2.5f), m, wall);
  b.box(Vec3(-0.1f, 4, 0), Vec3(4, 4.1f, 2.5f), m, wall);
  b.box(Vec3(-0.1f, 0, 0), Vec3(0, 4, 2.5f), m, wall);
  b.box(Vec3(4, -0.1f, 0), Vec3(4.1f, lo, 2.5f), m, wall);
  b.box(Vec3(4, hi, 0), Vec3(4.1f, 4.1f, 2.5f), m, wall);
  b.box(Vec3(4, lo, 2.1f), Vec3(4.1f, hi, 2.5f), m, wall);
  if (cover_right) {  // the right space's other walls; a terrace has a 1 m parapet
    b.box(Vec3(4.1f, -0.1f, 0), Vec3(8.2f, 0, 2.5f), m, wall);
    b.box(Vec3(4.1f, 4, 0), Vec3(8.2f, 4.1f, 2.5f), m, wall);
    b.box(Vec3(8.1f, 0, 0), Vec3(8.2f, 4, 2.5f), m, wall);
  } else {
    b.box(Vec3(8.1f, 0, 0), Vec3(8.2f, 4, 1.0f), m, wall);
  }
  if (!frame.empty()) {
    const int f = b.addObject("frame_0", frame);
    b.box(Vec3(4, lo, 0), Vec3(4.1f, lo + 0.04f, 2.1f), m, f);
    b.box(Vec3(4, hi - 0.04f, 0), Vec3(4.1f, hi, 2.1f), m, f);
  }
  const int floor = b.addObject("floor_0", "floor"), ceiling = b.addObject("ceiling_0", "ceiling");
  b.quad(Vec3(0, 0, 0), Vec3(8.1f, 0, 0), Vec3(8.1f, 4, 0), Vec3(0, 4, 0), m, floor);
  const float ceiling_end = cover_right ? 8.1f : 4.1f;
  b.quad(Vec3(0, 0, 2.5f), Vec3(0, 4, 2.5f), Vec3(ceiling_end, 4, 2.5f), Vec3(ceiling_end, 0, 2.5f), m, ceiling);
  return b.build();
}

assets::Region box2d(float x0, float y0, float x1, float y1) {
  assets::Region r;
  r.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return r;
}

}  // namespace

// A 2.4 m wide room with a pendant lamp (category lamp, 1.85-2.4 m) over its middle: one
// room. Furniture is neither wall nor low ceiling; the lamp as a low ceiling left two 0.9 m
// passages beside it, and the room split there (a Sweet Home 3D flat's hall and living room).
TEST(RoomSegmentation, APendantLampDoesNotSplitItsRoom) {
  using assets::Vec3;
  auto room = [](const std::string& lamp_category) {
    assets::SceneBuilder b;
    const int m = b.addMaterial("m", Vec3(0.9f, 0.9f, 0.7f));
    b.box(Vec3(0, 0, 0), Vec3(5, 2.4f, 2.5f), m, b.addObject("box", "wall"), true);
    b.box(Vec3(2.2f, 0.9f, 1.85f), Vec3(2.8f, 1.5f, 2.4f), m, b.addObject("lamp_0", lamp_category));
    return b.build();
  };
  const auto rooms = assets::segmentRooms(room("lamp"));
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_GE(assets::roomIoU(box2d(0, 0, 5, 2.4f), rooms[0]), 0.95f);
  // The same box as a piece of the building (a beam, a soffit) is a low ceiling, and splits.
  EXPECT_EQ(assets::segmentRooms(room("beam")).size(), 2u);
}

// Where covered floor meets floor open to the sky the building ends: a room's 2.6 m opening
// (a garage door's, a glass front's) onto a terrace, too wide for the distance rule, still
// bounds the room. With a ceiling over both sides the same opening joins them into one space.
TEST(RoomSegmentation, TheCeilingsEdgeBoundsARoomOpenToATerrace) {
  const auto inside = box2d(0, 0, 4, 4);
  const auto open = assets::segmentRooms(twoSpaces(2.6f, "", false));
  ASSERT_FALSE(open.empty());
  EXPECT_GE(assets::matchRooms({inside}, open)[0].iou, 0.9f);
  const auto covered = assets::segmentRooms(twoSpaces(2.6f, "", true));
  ASSERT_EQ(covered.size(), 1u);
  EXPECT_LT(assets::roomIoU(inside, covered[0]), 0.6f);
}

// Doors and windows mark a room's edge (a French window's two jambs, category window, in a
// 1.6 m opening), but a "door" wider than 2 m is an arch: the spaces on both sides are one room.
TEST(RoomSegmentation, WindowsMarkEdgesAndArchesDoNot) {
  const auto left = box2d(0, 0, 4, 4), right = box2d(4.1f, 0, 8.1f, 4);
  for (const char* frame : {"door", "window"}) {
    SCOPED_TRACE(frame);
    const auto rooms = assets::segmentRooms(twoSpaces(1.6f, frame, true));
    ASSERT_EQ(rooms.size(), 2u);
    const auto m = assets::matchRooms({left, right}, rooms);
    EXPECT_GE(m[0].iou, 0.9f);
    EXPECT_GE(m[1].iou, 0.9f);
  }
  EXPECT_EQ(assets::segmentRooms(twoSpaces(2.6f, "door", true)).size(), 1u);
  assets::RoomSegmentationConfig wide;
  wide.max_door_width = 3.0f;
  EXPECT_EQ(assets::segmentRooms(twoSpaces(2.6f, "door", true), wide).size(), 2u);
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
  EXPECT_EQ(rep.open_dropped, 2);  // the ground around the house, cut in two by the eaves' edge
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

// Sweet Home 3D's 9 example homes (in Debian's jar) with their room polygons withheld: issue
// #18's bar, a segment with IoU >= 0.7 for at least 80 % of the rooms (70 of the 84 with a
// floor when measured). Two homes room by room: a one-bedroom flat is found whole; in the
// four-bedroom house the corridor, open to the living room, is not, nor the terrace (open
// ground). Measured, with a margin.
TEST(RoomSegmentation, SweetHomeExamplesWithTheirRoomsWithheld) {
  SKIP_WITHOUT_SWEETHOME3D();
  const fs::path dir = testkit::scratchDir("segment_sh3d");
  const std::map<std::string, std::map<std::string, float>> measured = {
      {"1BedroomApartmentWithRoundWall", {{"Bedroom", 0.942f}, {"Living room", 0.981f}, {"Bathroom", 0.964f}}},
      {"4BedroomHouse",
       {{"Bathroom", 0.953f},
        {"Terrace", 0.0f},
        {"Bedroom #3", 0.959f},
        {"Bedroom #4", 0.942f},
        {"Bathroom_2", 0.950f},
        {"Corridor", 0.227f},
        {"Living room", 0.747f},
        {"Bedroom #2", 0.959f},
        {"unknown", 0.917f},
        {"Bedroom #1", 0.951f},
        {"Kitchen", 0.923f}}}};
  std::size_t rooms_total = 0, matched = 0, homes = 0;
  for (const auto& [home, text] : testkit::sweetHomeExamples()) {
    SCOPED_TRACE(home);
    ++homes;
    const fs::path xml = dir / (home + ".xml");
    testkit::writeText(xml, text);
    std::vector<std::string> warnings;
    const assets::Scene s = assets::loadSweetHome(xml, "", &warnings).scene;
    const auto segments = assets::segmentRooms(s);
    const auto m = assets::matchRooms(s.regions, segments);
    rooms_total += m.size();
    for (const auto& r : m) matched += r.iou >= 0.7f;
    if (home == "1BedroomApartmentWithRoundWall") {
      // Three rooms on one level: the walls' tops, level under no ceiling, are no floor of rooms.
      EXPECT_EQ(segments.size(), 3u);
      for (const auto& r : segments) EXPECT_EQ(r.level, 0) << r.name;
    }
    const auto it = measured.find(home);
    if (it == measured.end()) continue;
    ASSERT_EQ(s.regions.size(), it->second.size());
    for (const auto& r : m) {
      const std::string& name = s.regions[std::size_t(r.truth)].name;
      ASSERT_TRUE(it->second.count(name)) << name;
      EXPECT_NEAR(r.iou, it->second.at(name), 0.03f) << name;
    }
  }
  EXPECT_EQ(homes, 9u);
  EXPECT_EQ(rooms_total, 84u);
  EXPECT_GE(double(matched), 0.8 * double(rooms_total)) << matched << " of " << rooms_total;
  fs::remove_all(dir);
}

// A mesh that names no rooms: import segments them and types them by their contents where the
// contents say (a bed: a bedroom); where nothing does (a crate, a bench, a table), gen-tasks'
// instructions and dialogs speak of turns, doors and objects, never of "the unknown", and the
// stats say so.
TEST(RoomSegmentation, UnlabelledHouseGetsRoomsAndEpisodesThatDoNotNameThem) {
  const fs::path dir = testkit::scratchDir("segment_cli");
  assets::saveScene(testkit::threeRoomFlat(), dir / "furnished.glb");
  auto r = testkit::runEmnav("import " + q(dir / "furnished.glb") + " --out " + q(dir / "typed" / "furnished"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("room types: 0 from their names, 2 from their contents, 1 unknown"), std::string::npos) << r.out;
  std::multiset<std::string> typed;
  const auto typed_info = readJson(dir / "typed" / "furnished" / "house.json");
  for (const auto& room : typed_info["rooms"]) typed.insert(room["label"]);
  EXPECT_EQ(typed, (std::multiset<std::string>{"bedroom", "living room", "unknown"}));

  assets::saveScene(testkit::threeRoomFlat("crate", "bench"), dir / "flat.glb");
  r = testkit::runEmnav("import " + q(dir / "flat.glb") + " --out " + q(dir / "houses" / "flat"), dir);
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
        for (const char* o : {"crate", "table", "bench"}) objects += t.find(o) != std::string::npos;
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
