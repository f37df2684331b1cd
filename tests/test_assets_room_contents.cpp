// Rooms typed by what is in them (assets/room_contents.h), rooms told outdoors by the building
// around them (assets/room_outdoors.h) and open plans cut into zones (assets/room_zones.h), on
// rooms built here: walls, a ceiling or none, doors on the outline and pieces of furniture as
// boxes of their categories.
#include "assets/room_contents.h"
#include "assets/room_outdoors.h"
#include "assets/room_zones.h"
#include "assets/scene_builder.h"

#include <gtest/gtest.h>

using namespace emnav::assets;

namespace {

struct Piece {
  const char* category;
  float x, y;  // centre, in the room's frame (0..w, 0..d)
  float size = 0.6f, height = 0.8f;
  float depth = 0;  // along y; 0: as `size`
};

struct RoomSpec {
  float w = 4.0f, d = 3.0f;
  bool ceiling = true;
  bool walls = true;  // all four, 2.6 m high; false: one wall (the house's) on y = d, and a 1.1 m parapet
  int doors = 1;      // on the wall y = 0
  std::vector<Piece> pieces;
};

// One room at the origin; its region is 0.
Scene buildRoom(const RoomSpec& s) {
  SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(0.8f, 0.8f, 0.8f));
  b.box(Vec3(0, 0, -0.2f), Vec3(s.w, s.d, 0), m, b.addObject("floor", "floor"));
  const int wall = b.addObject("walls", "wall");
  const float h = 2.6f, t = 0.1f;
  if (s.walls) {
    b.box(Vec3(-t, -t, 0), Vec3(s.w + t, 0, h), m, wall);
    b.box(Vec3(-t, s.d, 0), Vec3(s.w + t, s.d + t, h), m, wall);
    b.box(Vec3(-t, 0, 0), Vec3(0, s.d, h), m, wall);
    b.box(Vec3(s.w, 0, 0), Vec3(s.w + t, s.d, h), m, wall);
  } else {
    b.box(Vec3(-t, s.d, 0), Vec3(s.w + t, s.d + t, 2 * h), m, wall);  // the house
    b.box(Vec3(-t, -t, 0), Vec3(s.w + t, 0, 1.1f), m, b.addObject("parapet", "railing"));
    b.box(Vec3(-t, 0, 0), Vec3(0, s.d, 1.1f), m, b.addObject("parapet", "railing"));
    b.box(Vec3(s.w, 0, 0), Vec3(s.w + t, s.d, 1.1f), m, b.addObject("parapet", "railing"));
  }
  if (s.ceiling) b.box(Vec3(-t, -t, h), Vec3(s.w + t, s.d + t, h + 0.2f), m, b.addObject("ceiling", "ceiling"));
  for (int k = 0; k < s.doors; ++k) {
    const float x = s.w * float(k + 1) / float(s.doors + 1);
    b.box(Vec3(x - 0.4f, -0.05f, 0), Vec3(x + 0.4f, 0.05f, 2.0f), m, b.addObject("door", "door"));
  }
  for (const Piece& p : s.pieces) {
    const float d = p.depth > 0 ? p.depth : p.size;
    b.box(Vec3(p.x - p.size / 2, p.y - d / 2, 0), Vec3(p.x + p.size / 2, p.y + d / 2, p.height), m,
          b.addObject(p.category, p.category));
  }
  Region r;
  r.name = "room";
  r.label = "unknown";
  r.polygon = {Vec2(0, 0), Vec2(s.w, 0), Vec2(s.w, s.d), Vec2(0, s.d)};
  b.addRegion(r);
  return b.build();
}

std::string typeOf(const RoomSpec& s) { return roomTypeFromContents(buildRoom(s), 0); }

}  // namespace

TEST(RoomContents, PlumbingDecidesBathroomsToiletsAndKitchens) {
  EXPECT_EQ(typeOf({.pieces = {{"bathtub", 1, 1}, {"washbasin", 3, 1}}}), "bathroom");
  EXPECT_EQ(typeOf({.pieces = {{"washbasin", 1, 1}, {"washing machine", 3, 1}, {"cabinet", 2, 2}}}), "bathroom");
  EXPECT_EQ(typeOf({.w = 1.5f, .d = 1.5f, .pieces = {{"toilet", 0.75f, 0.75f}}}), "toilet");
  EXPECT_EQ(typeOf({.pieces = {{"toilet", 1, 1}}}), "bathroom");  // 12 m²: a bathroom with a toilet
  EXPECT_EQ(typeOf({.pieces = {{"stove", 1, 1}, {"fridge", 3, 1}}}), "kitchen");
  EXPECT_EQ(typeOf({.pieces = {{"kitchen cabinet", 1, 1}, {"kitchen cabinet", 2, 1}}}), "kitchen");
  // One kitchen cabinet is a cabinet; a dishwasher is a kitchen's.
  EXPECT_EQ(typeOf({.pieces = {{"kitchen cabinet", 1, 1}}}), "");
  EXPECT_EQ(typeOf({.pieces = {{"dishwasher", 1, 1}}}), "kitchen");
  // An open plan: the kitchen is a corner of the living room.
  EXPECT_EQ(typeOf({.w = 7, .d = 5, .pieces = {{"stove", 1, 1}, {"fridge", 2, 1}, {"sofa", 5, 3}}}), "living room");
  EXPECT_EQ(typeOf({.pieces = {{"car", 2, 1.5f, 1.8f, 1.4f}, {"fridge", 3.5f, 2.5f}}}), "garage");
  // A door for a car (2.4 m) on the outline: a garage, with or without the car.
  EXPECT_EQ(typeOf({.w = 6, .d = 3, .pieces = {{"door", 3, 0, 2.4f, 2.0f}, {"shelf", 1, 2.5f}}}), "garage");
  EXPECT_EQ(typeOf({.w = 6, .d = 3, .pieces = {{"door", 3, 0, 1.6f, 2.0f}, {"shelf", 1, 2.5f}}}), "");
}

TEST(RoomContents, FurnitureTellsBedroomsOfficesLivingAndDiningRooms) {
  EXPECT_EQ(typeOf({.pieces = {{"bed", 2, 1.5f}, {"desk", 3.5f, 0.5f}, {"wardrobe", 0.5f, 2.5f}}}), "bedroom");
  EXPECT_EQ(typeOf({.pieces = {{"desk", 2, 1}, {"chair", 2, 2}, {"armchair", 3.5f, 2.5f}}}), "office");
  EXPECT_EQ(typeOf({.pieces = {{"desk", 1, 1}, {"sofa", 3, 2}, {"tv", 3, 0.5f}, {"armchair", 1, 2.5f}}}),
            "living room");
  // A library: shelves of books outweigh a sofa; one bookshelf in a corridor does not make a study.
  EXPECT_EQ(
      typeOf({.pieces =
                  {{"bookshelf", 0.5f, 0.5f}, {"bookshelf", 1.5f, 0.5f}, {"bookshelf", 2.5f, 0.5f}, {"sofa", 2, 2}}}),
      "office");
  EXPECT_EQ(typeOf({.w = 1.4f, .d = 6, .doors = 3, .pieces = {{"bookshelf", 0.5f, 3}}}), "hallway");
  EXPECT_EQ(typeOf({.pieces = {{"fireplace", 2, 2.7f}, {"armchair", 2, 1}}}), "living room");
  EXPECT_EQ(typeOf({.pieces = {{"dining table", 2, 1.5f, 1.2f}, {"chair", 1, 1.5f}, {"chair", 3, 1.5f}}}),
            "dining room");
  EXPECT_EQ(typeOf({.pieces = {{"washing machine", 1, 1}, {"dryer", 2, 1}}}), "laundry room");
  EXPECT_EQ(typeOf({.pieces = {{"exercise machine", 2, 1.5f}}}), "gym");
}

TEST(RoomContents, StorageOnlyRoomsAreClosetsWhenSmallWithOneDoor) {
  const std::vector<Piece> storage = {{"wardrobe", 0.5f, 0.5f}, {"shelf", 1.5f, 1.5f}};
  EXPECT_EQ(typeOf({.w = 2, .d = 2, .pieces = storage}), "closet");
  EXPECT_EQ(typeOf({.w = 2, .d = 2, .doors = 2, .pieces = storage}), "");  // a passage, not a closet
  EXPECT_EQ(typeOf({.w = 4, .d = 3, .pieces = storage}), "");              // 12 m²: a room with wardrobes
}

TEST(RoomContents, StairsHallwaysAndRoomsThatSayNothing) {
  EXPECT_EQ(typeOf({.w = 3, .d = 3, .pieces = {{"stairs", 1.5f, 1.5f, 2.6f, 2.6f}}}), "stairs");
  EXPECT_EQ(typeOf({.w = 5, .d = 4, .pieces = {{"stairs", 1, 1, 1.2f, 2.6f}}}), "hallway");
  EXPECT_EQ(typeOf({.w = 5, .d = 4, .pieces = {{"stairs", 1, 1, 1.2f, 2.6f}, {"armchair", 4, 3}}}), "living room");
  EXPECT_EQ(typeOf({.w = 1.2f, .d = 6, .doors = 3, .pieces = {}}), "hallway");
  EXPECT_EQ(typeOf({.w = 1.2f, .d = 6, .doors = 1, .pieces = {}}), "");  // narrow, but a dead end
  EXPECT_EQ(typeOf({}), "");
  // Lamps, plants, rugs and radiators are in every kind of room: they say nothing.
  EXPECT_EQ(typeOf({.pieces = {{"lamp", 1, 1}, {"plant", 2, 2}, {"rug", 2, 1}, {"radiator", 3, 0.2f}}}), "");
  const Scene s = buildRoom({.pieces = {{"bed", 2, 1.5f}, {"lamp", 1, 1}, {"radiator", 3, 0.2f}, {"chair", 1, 2}}});
  EXPECT_EQ(furnitureCount(s, 0), 2);
  EXPECT_EQ(furnitureCategoryCounts(s, 0), (std::map<std::string, int>{{"bed", 1}, {"chair", 1}}));
}

TEST(RoomContents, WhereNoCategorySaysWorktopsDoorsAndSizeDo) {
  // Kitchen cabinets drawn as plain boxes: 2.4 m of worktop-sized ones make a kitchen; sideboards
  // (0.45 m deep), tables (0.75 m high) and too short a run do not.
  auto boxes = [](float depth, float height, float run) {
    return std::vector<Piece>{{"furniture", 0.1f + run / 4, 2.6f, run / 2, height, depth},
                              {"furniture", 0.1f + 3 * run / 4, 2.6f, run / 2, height, depth}};
  };
  EXPECT_EQ(typeOf({.pieces = boxes(0.6f, 0.9f, 2.4f)}), "kitchen");
  EXPECT_EQ(typeOf({.pieces = boxes(0.45f, 0.9f, 2.4f)}), "");
  EXPECT_EQ(typeOf({.pieces = boxes(0.6f, 0.75f, 2.4f)}), "");
  EXPECT_EQ(typeOf({.pieces = boxes(0.6f, 0.9f, 1.2f)}), "");
  // A bed among them makes the room a bedroom still.
  auto with_bed = boxes(0.6f, 0.9f, 2.4f);
  with_bed.push_back({"bed", 2, 1, 1.4f, 0.5f});
  EXPECT_EQ(typeOf({.pieces = with_bed}), "bedroom");
  // Three doors in 6 m² leave no floor to stay on: a hall, even wide; in 16 m² a room.
  EXPECT_EQ(typeOf({.w = 3, .d = 2, .doors = 3, .pieces = {}}), "hallway");
  EXPECT_EQ(typeOf({.w = 4, .d = 4, .doors = 3, .pieces = {}}), "");
  // An empty cupboard-sized room is a closet where the file draws fixtures elsewhere; where it
  // draws none (an IFC model without furniture) it may be a WC whose toilet was left out.
  const RoomSpec cupboard = {.w = 1.0f, .d = 1.4f, .pieces = {}};
  EXPECT_EQ(typeOf(cupboard), "");
  RoomSpec beside_a_bathroom = cupboard;
  beside_a_bathroom.pieces = {{"washbasin", 3.0f, 0.7f}};  // outside the room's outline
  const Scene s = buildRoom(beside_a_bathroom);
  ASSERT_EQ(s.objects.back().region, -1);
  EXPECT_EQ(roomTypeFromContents(s, 0), "closet");
  RoomSpec furnished = beside_a_bathroom;
  furnished.pieces.push_back({"furniture", 0.5f, 0.7f, 0.3f});
  EXPECT_EQ(typeOf(furnished), "");
  RoomSpec larger = beside_a_bathroom;
  larger.w = 2.0f;  // 2.8 m²: a small room, not a cupboard
  EXPECT_EQ(typeOf(larger), "");
}

TEST(RoomOutdoors, NothingOverheadAndOpenSidesMakeABalconyOrATerrace) {
  // Outdoors, against the house: a balcony 1.5 m deep, a terrace 4 m deep, tables and chairs on
  // them (furniture says nothing against the sky).
  const std::vector<Piece> seats = {{"dining table", 1.5f, 0.7f}, {"chair", 0.5f, 0.7f}, {"armchair", 2.8f, 0.7f}};
  const RoomSpec balcony = {.w = 4, .d = 1.5f, .ceiling = false, .walls = false, .doors = 0, .pieces = seats};
  EXPECT_TRUE(isOutdoors(buildRoom(balcony), 0));
  EXPECT_EQ(typeOf(balcony), "balcony");
  RoomSpec terrace = balcony;
  terrace.d = 4;
  EXPECT_EQ(typeOf(terrace), "terrace");
  // A parasol over the terrace is furniture, not a roof.
  terrace.pieces.push_back({"furniture", 2, 2, 2.5f, 2.3f});
  EXPECT_EQ(typeOf(terrace), "terrace");
  // Indoors: walls all round but no ceiling (a Sweet Home 3D room drawn without one), or open
  // sides under a roof (a carport, a loggia).
  EXPECT_FALSE(isOutdoors(buildRoom({.ceiling = false, .pieces = {}}), 0));
  RoomSpec covered = terrace;
  covered.ceiling = true;
  EXPECT_FALSE(isOutdoors(buildRoom(covered), 0));
  EXPECT_EQ(typeOf({.ceiling = false, .pieces = {{"dining table", 2, 1.5f}, {"chair", 1, 1.5f}, {"chair", 3, 1.5f}}}),
            "dining room");
}

TEST(RoomZones, AnOpenPlanIsCutIntoALivingAndAKitchenZone) {
  // 8 x 4 m: a kitchen along the west end, a sofa and a tv at the east end.
  RoomSpec plan = {.w = 8,
                   .d = 4,
                   .pieces = {{"stove", 0.5f, 1},
                              {"fridge", 0.5f, 2.5f},
                              {"sink", 1.2f, 3.5f},
                              {"sofa", 6.5f, 2},
                              {"tv", 7.6f, 2},
                              {"dining table", 3, 2}}};
  Scene s = buildRoom(plan);
  EXPECT_EQ(roomTypeFromContents(s, 0), "living room");
  const int zone = splitOpenPlan(s, 0);
  ASSERT_EQ(zone, 1);
  ASSERT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(s.regions[0].label, "living room");
  EXPECT_EQ(s.regions[1].label, "kitchen");
  EXPECT_EQ(s.regions[1].name, "room kitchen");
  EXPECT_NEAR(s.regions[0].area() + s.regions[1].area(), 32.0f, 1e-3f);  // the cut loses no floor
  // The cut is the bisector of the kitchen's centre (x ~ 0.73) and the lounge's (x 7.05): the
  // dining table, at x = 3, is the kitchen's (a kitchen-diner).
  EXPECT_NEAR(s.regions[1].area(), 4 * (0.7333f + 7.05f) / 2, 0.05f);
  for (const Object& o : s.objects) {
    const std::string& c = s.categories[std::size_t(o.category)];
    if (c == "stove" || c == "fridge" || c == "sink" || c == "dining table") {
      EXPECT_EQ(o.region, 1) << c;
    }
    if (c == "sofa" || c == "tv") {
      EXPECT_EQ(o.region, 0) << c;
    }
  }
  EXPECT_EQ(roomTypeFromContents(s, 1), "kitchen");
  EXPECT_EQ(roomTypeFromContents(s, 0), "living room");
  // Not an open plan: a kitchen alone, or one too small to be a zone of its own (a kitchenette
  // of 2 m² by the sofa).
  Scene kitchen = buildRoom({.pieces = {{"stove", 1, 1}, {"fridge", 3, 1}}});
  EXPECT_EQ(splitOpenPlan(kitchen, 0), -1);
  Scene small = buildRoom({.w = 5, .d = 2, .pieces = {{"stove", 0.3f, 1}, {"sofa", 2.5f, 1}}});
  EXPECT_EQ(splitOpenPlan(small, 0), -1);
  EXPECT_EQ(small.regions.size(), 1u);
}
