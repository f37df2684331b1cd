// The furniture kind table: its rows are the assets layer's category list in order, every
// kind and shape variant (and every preset) builds triangles that stay inside the item's
// footprint in all four orientations (which also checks the table's `fronted` column: a
// handle on an unfronted body would stick out), and asking the generator for a kind, or a
// variant, it does not have is an internal error (exit code 3), not bad input.
#include "assets/core/check.h"
#include "assets/furniture_categories.h"
#include "scenes/furniture_kinds.h"

#include <gtest/gtest.h>

using namespace emnav;
using scenes::Item;

namespace {

// One empty 6 m x 6 m room and a house style to draw items for.
struct Room6 {
  scenes::FloorPlan plan;
  scenes::Rng rng{7};
  scenes::HouseStyle style = scenes::makeHouseStyle(rng);
  Room6() {
    scenes::Room r;
    r.cell = {0, 0, 6, 6};
    r.interior = r.cell.shrunk(0.075f);
    plan.rooms.push_back(r);
  }
  Item make(const std::string& name, int variant = -1) {
    return scenes::makeItem(name, plan, plan.rooms[0], style, rng, variant);
  }
};

// Builds `it` centred at (3, 3) turned by `quarter`; returns its plan bounds and colour.
struct Built {
  scenes::Rect bounds;
  std::string color;
  std::size_t triangles = 0;
};
Built build(Item it, int quarter, const scenes::HouseStyle& style) {
  it.quarter = quarter;
  it.footprint = scenes::footprintAt({3.0f, 3.0f}, quarter, it.w, it.d);
  assets::SceneBuilder b;
  scenes::MaterialCache mats(b, style);
  const int id = b.addObject("item", it.category);
  Built out;
  out.color = scenes::buildItem(it, b, id, mats);
  const assets::Scene s = b.build();
  const auto& o = s.objects.at(std::size_t(id - 1));
  out.bounds = {o.bounds.min.x(), o.bounds.min.y(), o.bounds.max.x(), o.bounds.max.y()};
  out.triangles = s.triangles.size();
  return out;
}

void expectInsideFootprint(const Item& it, const scenes::HouseStyle& style) {
  for (int q = 0; q < 4; ++q) {
    const Built b = build(it, q, style);
    const scenes::Rect f = scenes::footprintAt({3.0f, 3.0f}, q, it.w, it.d);
    const std::string what = it.category + " variant " + std::to_string(it.variant) + " quarter " + std::to_string(q);
    EXPECT_GT(b.triangles, 0u) << what;
    EXPECT_FALSE(b.color.empty()) << what;
    EXPECT_TRUE(b.bounds.x0 >= f.x0 - 1e-3f && b.bounds.y0 >= f.y0 - 1e-3f && b.bounds.x1 <= f.x1 + 1e-3f &&
                b.bounds.y1 <= f.y1 + 1e-3f)
        << what << " sticks out of its " << it.w << " x " << it.d << " m footprint";
  }
}

}  // namespace

TEST(FurnitureKinds, TableRowsAreTheAssetsFirstCategoriesInOrder) {
  const auto& all = assets::furnitureCategoryNames();
  ASSERT_EQ(scenes::furnitureKinds().size(), 34u);
  ASSERT_GT(all.size(), 34u);  // and the categories only real homes have after them
  EXPECT_EQ(scenes::furnitureCategories(), std::vector<std::string>(all.begin(), all.begin() + 34));
  for (const std::string& name : scenes::furnitureCategories()) {
    const scenes::FurnitureKind& k = scenes::furnitureKind(name);
    EXPECT_EQ(k.name, name);
    EXPECT_GE(k.variants, 1) << name;
  }
}

TEST(FurnitureKinds, EveryKindAndVariantStaysInsideItsFootprint) {
  Room6 room;
  int built = 0;
  for (const scenes::FurnitureKind& k : scenes::furnitureKinds())
    for (int v = 0; v < k.variants; ++v) {
      Item it = room.make(k.name, v);
      EXPECT_EQ(it.category, k.name);
      it.variant = v;  // a fridge's width picks its variant: build both anyway
      expectInsideFootprint(it, room.style);
      ++built;
    }
  EXPECT_EQ(built, 72);
}

TEST(FurnitureKinds, PresetsAreKindsWithTheirVariantPinned) {
  Room6 room;
  const struct {
    const char* preset;
    const char* kind;
    int variant;
  } presets[] = {{"office chair", "chair", 2}, {"wall cabinet", "cabinet", 1}, {"kitchen sink", "sink", 2}};
  for (const auto& p : presets) {
    const Item it = room.make(p.preset);
    EXPECT_EQ(it.category, p.kind) << p.preset;
    EXPECT_EQ(it.variant, p.variant) << p.preset;
    expectInsideFootprint(it, room.style);
  }
  // A kitchen sink is a counter unit: 0.8 x 0.6 x 0.9 m.
  const Item sink = room.make("kitchen sink");
  EXPECT_FLOAT_EQ(sink.w, 0.8f);
  EXPECT_FLOAT_EQ(sink.d, 0.6f);
  EXPECT_FLOAT_EQ(sink.h, 0.9f);
}

TEST(FurnitureKindsDeathTest, AnUnknownKindIsAnInternalError) {
  const auto internal = ::testing::ExitedWithCode(kCheckExitCode);
  EXPECT_EXIT(scenes::furnitureKind("throne"), internal, "internal error.*unknown furniture kind \"throne\"");
  Room6 room;
  EXPECT_EXIT(room.make("throne"), internal, "unknown furniture kind \"throne\"");
  EXPECT_EXIT(room.make("chair", 2), internal, "chair has no variant 2");
  Item it = room.make("chair");
  it.category = "Chair_03";  // an imported name that was never mapped to a category
  EXPECT_EXIT(build(it, 0, room.style), internal, "unknown furniture kind \"Chair_03\"");
}
