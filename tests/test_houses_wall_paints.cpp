// Wall paints (scenes/house_style.h): the "homes" palette paints as homes mostly are (white or
// off-white bases in about three houses of five, pale paints in most of the rest, a full colour
// rarely; accents pale), and repainting touches the walls only: the same seed gives the same
// floors, woods, fabrics, plan and furniture as the saturated palette.
#include "scenes/house_generator.h"
#include "scenes/house_style.h"

#include <gtest/gtest.h>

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
