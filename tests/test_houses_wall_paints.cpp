// Wall paints (scenes/house_style.h): the "homes" palette paints as homes mostly are (white or
// off-white bases in about three houses of five, pale paints in most of the rest, a full colour
// rarely; accents pale), and repainting touches the walls only: the same seed gives the same
// floors, woods, fabrics, plan and furniture as the saturated palette; "textured" adds wall
// finishes (tiles, wallpaper) to the homes paints.
#include "scenes/house_generator.h"
#include "scenes/house_style.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace emnav;
using namespace emnav::scenes;

namespace {

float luminance(const assets::Vec3& c) { return 0.3f * c.x() + 0.59f * c.y() + 0.11f * c.z(); }

}  // namespace

TEST(WallPaints, HomesPaintMostlyWhiteAndPale) {
  int white = 0, pale = 0, strong = 0, accents_pale = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    Rng style_rng(Rng::mix(std::uint64_t(i))), wall_rng(Rng::mix(std::uint64_t(i) + 1000));
    HouseStyle s = makeHouseStyle(style_rng);
    paintWalls(s, "homes", wall_rng);
    const float l = luminance(s.wall_base.rgb);
    if (s.wall_base.name == "white")
      ++white;
    else if (l > 0.75f)
      ++pale;
    else
      ++strong;
    accents_pale += luminance(s.wall_accent1.rgb) > 0.75f && luminance(s.wall_accent2.rgb) > 0.75f;
  }
  EXPECT_NEAR(double(white) / n, 0.6, 0.07);
  EXPECT_NEAR(double(pale) / n, 0.35, 0.07);
  EXPECT_LT(double(strong) / n, 0.1);
  EXPECT_EQ(accents_pale, n);
  // The saturated palette, for contrast: most bases are neither white nor pale.
  int sat_white = 0;
  for (int i = 0; i < n; ++i) {
    Rng style_rng(Rng::mix(std::uint64_t(i)));
    sat_white += makeHouseStyle(style_rng).wall_base.name == "white";
  }
  EXPECT_LT(sat_white, white / 2);
}

TEST(WallPaints, RepaintingChangesTheWallsAndNothingElse) {
  for (std::uint64_t seed : {3, 4}) {
    HouseParams p;
    p.seed = seed;
    p.plan.generator = "homes";
    p.plan.floors = 0;
    p.render_colors = false;
    const House a = generateHouse(p);
    p.walls = "homes";
    const House b = generateHouse(p);
    EXPECT_EQ(a.style.wood_floor.name, b.style.wood_floor.name);
    EXPECT_EQ(a.style.tile_floor.name, b.style.tile_floor.name);
    EXPECT_EQ(a.style.fabrics[0].name, b.style.fabrics[0].name);
    ASSERT_EQ(a.furniture.size(), b.furniture.size());
    for (std::size_t i = 0; i < a.furniture.size(); ++i) EXPECT_EQ(a.furniture[i].category, b.furniture[i].category);
    EXPECT_EQ(a.plan.rooms.size(), b.plan.rooms.size());
    EXPECT_EQ(houseInfo(b)["params"]["walls"], "homes");
    EXPECT_FALSE(houseInfo(a)["params"].contains("walls"));
  }
}

// `--walls textured`: the homes palette's paints (the same draw), with bathrooms and toilets
// mostly tiled and some rooms papered. Tiles cover a room's walls from the floor to the
// style's tile height and paint the rest; textured walls carry world-anchored texture
// coordinates, so a pattern runs on across the pieces a door or window cuts a wall into.
TEST(WallFinishes, TexturedTilesBathroomsAndPapersSomeRooms) {
  int wet = 0, tiled = 0, houses_papered = 0, checked_tiles = 0, checked_paper = 0;
  const int n = 12;
  for (int seed = 1; seed <= n; ++seed) {
    HouseParams p;
    p.seed = std::uint64_t(seed);
    p.plan.generator = "homes";
    p.plan.floors = 0;
    p.render_colors = false;
    p.walls = "homes";
    const House homes = generateHouse(p);
    p.walls = "textured";
    const House h = generateHouse(p);
    EXPECT_EQ(h.style.wall_base.rgb, homes.style.wall_base.rgb);
    ASSERT_EQ(h.plan.rooms.size(), homes.plan.rooms.size());
    ASSERT_EQ(h.furniture.size(), homes.furniture.size());
    ASSERT_EQ(h.style.room_finishes.size(), h.plan.rooms.size());
    EXPECT_TRUE(homes.style.room_finishes.empty());
    const nlohmann::json info = houseInfo(h);
    EXPECT_EQ(info["params"]["walls"], "textured");
    EXPECT_FALSE(houseInfo(homes)["rooms"][0].contains("wall_finish"));
    const assets::Scene& sc = h.scene;
    const int tile_m = [&] {
      for (std::size_t m = 0; m < sc.materials.size(); ++m)
        if (sc.materials[m].texture >= 0 &&
            sc.textures[std::size_t(sc.materials[m].texture)].source == "procedural:wall_tiles")
          return int(m);
      return -1;
    }();
    bool papered = false;
    for (const Room& r : h.plan.rooms) {
      const WallFinish f = h.style.room_finishes[std::size_t(r.index)];
      EXPECT_EQ(info["rooms"][std::size_t(r.index)]["wall_finish"], wallFinishName(f));
      const bool is_wet = r.type == RoomType::kBathroom || r.type == RoomType::kToilet;
      wet += is_wet;
      tiled += f == WallFinish::kTiles;
      if (f == WallFinish::kTiles) EXPECT_TRUE(is_wet) << r.name;
      papered = papered || f == WallFinish::kWallpaper;
      // The room's wall triangles: tiles below the tile height, paint (or paper) above, and
      // every textured vertex's (u, v) its position in metres along the wall and up from the floor.
      const int wall_obj = [&] {
        for (const auto& o : sc.objects)
          if (o.name == "wall_" + r.name) return o.id;
        return -1;
      }();
      ASSERT_GT(wall_obj, 0) << r.name;
      const float split = r.floor_z + h.style.tile_height;
      for (std::size_t t = 0; t < sc.triangles.size(); ++t) {
        if (sc.triangle_object[t] != wall_obj || std::abs(sc.faceNormal(t).z()) > 0.5f) continue;
        // Only the wall faces, not the reveals of its doors (painted, the quad's own uv).
        const assets::Vec3 v0 = sc.positions[std::size_t(sc.triangles[t][0])];
        const bool faces_x = std::abs(sc.faceNormal(t).x()) > 0.5f;
        const float at = faces_x ? v0.x() : v0.y();
        const Rect& I = r.interior;
        if (std::min(std::abs(at - (faces_x ? I.x0 : I.y0)), std::abs(at - (faces_x ? I.x1 : I.y1))) > 1e-3f) continue;
        const assets::Vec3 mid =
            (v0 + sc.positions[std::size_t(sc.triangles[t][1])] + sc.positions[std::size_t(sc.triangles[t][2])]) / 3.0f;
        const float along = faces_x ? mid.y() : mid.x();
        if (along < (faces_x ? I.y0 : I.x0) || along > (faces_x ? I.y1 : I.x1)) continue;  // in the wall band
        const assets::Material& m = sc.materials[std::size_t(sc.triangle_material[t])];
        if (f == WallFinish::kPaint) {
          EXPECT_NE(sc.triangle_material[t], tile_m);
          continue;
        }
        const bool is_tile = sc.triangle_material[t] == tile_m;
        if (f == WallFinish::kWallpaper) EXPECT_FALSE(is_tile);
        float zmin = 1e9f, zmax = -1e9f;
        for (int k = 0; k < 3; ++k) {
          const assets::Vec3& v = sc.positions[std::size_t(sc.triangles[t][k])];
          zmin = std::min(zmin, v.z()), zmax = std::max(zmax, v.z());
          if (m.texture < 0) continue;
          const float uv_m = is_tile ? h.style.wall_tiles.uv_metres : h.style.wallpaper.uv_metres;
          const assets::Vec2& uv = sc.uvs[std::size_t(sc.triangles[t][k])];
          EXPECT_NEAR(uv.x() * uv_m, v.x() + v.y(), 1e-3f);
          EXPECT_NEAR(uv.y() * uv_m, v.z() - r.floor_z, 1e-3f);
        }
        if (f == WallFinish::kTiles) {
          if (is_tile) EXPECT_LE(zmax, split + 1e-4f) << r.name;
          if (!is_tile) EXPECT_GE(zmin, split - 1e-4f) << r.name;
          checked_tiles += is_tile;
        } else {
          EXPECT_GE(m.texture, 0) << r.name;  // the paper
          ++checked_paper;
        }
      }
    }
    houses_papered += papered;
  }
  ASSERT_GT(wet, 15);
  EXPECT_GT(double(tiled) / wet, 0.65);  // 85 % drawn
  EXPECT_LT(tiled, wet);
  EXPECT_GE(houses_papered, 1);  // 40 % drawn
  EXPECT_LT(houses_papered, n);
  EXPECT_GT(checked_tiles, 0);
  EXPECT_GT(checked_paper, 0);
}
