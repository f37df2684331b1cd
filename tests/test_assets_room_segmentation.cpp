// Rooms segmented from the walkable floor (assets/room_segmentation.h) and scored against true
// rooms (assets/region_match.h): a flat built here, the FZK-Haus with its labels withheld.
#include "assets/importer.h"
#include "assets/region_match.h"
#include "assets/room_segmentation.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>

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
