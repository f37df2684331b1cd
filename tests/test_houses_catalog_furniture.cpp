// Generated houses furnished from Sweet Home 3D's catalogs (scenes/catalog_furniture.h), when
// Debian's catalogs are installed: most items get a model of their own category; each model
// fills its item's box (its triangles inside the footprint and between the item's floor and
// top) and faces the room; the same seed gives the same house; the house's triangles stay
// bounded; house.json names every library by version and hash and every model by its creator;
// the nav graph, which collides with the models' boxes, is one component; the rest of the house
// (plan, items) is what the procedural house of the same seed has. Colour words of the default
// catalog's unshipped materials ("dkblue") become colours. No catalog: one line saying what to
// install.
#include "assets/core/error.h"
#include "assets/furniture_catalog.h"
#include "scenes/catalog_furniture.h"
#include "scenes/house_generator.h"
#include "sim/nav/graph_builder.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>

using namespace emnav;
using namespace emnav::scenes;

namespace {

std::shared_ptr<const CatalogFurniture> catalog() {
  static std::shared_ptr<const CatalogFurniture> c = [] {
    const auto paths = assets::defaultFurnitureLibraries();
    return paths.size() < 2 ? nullptr : std::make_shared<const CatalogFurniture>(assets::loadFurnitureCatalog(paths));
  }();
  return c;
}

House house(std::uint64_t seed, bool with_catalog) {
  HouseParams p;
  p.seed = seed;
  p.plan.generator = "homes";
  p.plan.floors = 0;
  p.render_colors = false;
  if (with_catalog) p.catalog = catalog();
  return generateHouse(p);
}

}  // namespace

TEST(CatalogFurniture, ModelsFillTheirItemsBoxesAndTheHouseStaysTheSame) {
  if (!catalog()) GTEST_SKIP() << "Debian's catalogs absent: apt-get install sweethome3d sweethome3d-furniture";
  std::size_t items = 0, modelled = 0;
  std::set<std::string> categories;
  for (std::uint64_t seed : {11, 12, 13, 14}) {
    const House h = house(seed, true), plain = house(seed, false);
    // The catalog changes what the pieces look like, nothing of the plan or of where they stand.
    ASSERT_EQ(h.furniture.size(), plain.furniture.size()) << "seed " << seed;
    for (std::size_t i = 0; i < h.furniture.size(); ++i) {
      const Item& it = h.furniture[i];
      EXPECT_EQ(it.category, plain.furniture[i].category);
      EXPECT_FLOAT_EQ(it.footprint.x0, plain.furniture[i].footprint.x0);
      ++items;
      if (h.furniture_model[std::size_t(i)] < 0) continue;
      ++modelled;
      const auto& m = catalog()->catalog().models[std::size_t(h.furniture_model[i])];
      EXPECT_EQ(m.category, it.category) << m.id;
      categories.insert(it.category);
      const assets::Aabb& b = h.scene.objects[std::size_t(h.furniture_object[i] - 1)].bounds;
      const float e = 2e-3f;
      EXPECT_GE(b.min.x(), it.footprint.x0 - e) << m.id;
      EXPECT_LE(b.max.x(), it.footprint.x1 + e) << m.id;
      EXPECT_GE(b.min.y(), it.footprint.y0 - e) << m.id;
      EXPECT_LE(b.max.y(), it.footprint.y1 + e) << m.id;
      EXPECT_NEAR(b.min.z(), it.z0, e) << m.id;
      EXPECT_NEAR(b.max.z(), it.top(), e) << m.id;
    }
    std::size_t model_tris = 0;
    for (std::size_t t = 0; t < h.scene.triangles.size(); ++t) {
      const int o = h.scene.triangle_object[t];
      for (std::size_t i = 0; i < h.furniture.size(); ++i)
        if (h.furniture_object[i] == o && h.furniture_model[i] >= 0) ++model_tris;
    }
    EXPECT_LE(model_tris, kHouseModelTrianglesMax + kModelTrianglesMax) << "seed " << seed;
    // house.json: the libraries by version and hash, each model by id and creator.
    const nlohmann::json info = houseInfo(h);
    ASSERT_EQ(info["furniture_catalog"].size(), catalog()->catalog().libraries.size());
    for (const auto& lib : info["furniture_catalog"]) {
      EXPECT_EQ(lib["hash"].get<std::string>().size(), 16u);
      EXPECT_FALSE(lib["version"].get<std::string>().empty());
    }
    int with_model = 0;
    for (const auto& f : info["furniture"]) {
      if (!f.contains("model")) continue;
      ++with_model;
      EXPECT_TRUE(f["model"].contains("creator"));
    }
    EXPECT_GT(with_model, 0);
    EXPECT_EQ(info["graph_settings"]["furniture_boxes"], true);
    // Same seed, same house.
    const House again = house(seed, true);
    EXPECT_EQ(again.scene.triangles.size(), h.scene.triangles.size());
    EXPECT_EQ(again.furniture_model, h.furniture_model);
  }
  EXPECT_GT(modelled * 2, items) << modelled << " of " << items << " items from the catalog";
  for (const char* c : {"bed", "sofa", "toilet", "chair"}) EXPECT_TRUE(categories.count(c)) << c;
}

TEST(CatalogFurniture, TheGraphCollidesWithTheModelsBoxesAndReachesEveryRoom) {
  if (!catalog()) GTEST_SKIP() << "Debian's catalogs absent: apt-get install sweethome3d sweethome3d-furniture";
  for (std::uint64_t seed : {21, 22}) {
    const House h = house(seed, true);
    sim::GraphBuilderConfig cfg;
    cfg.scan = "catalog";
    cfg.indoor = "rooms", cfg.passage_spots = true, cfg.furniture_boxes = true;
    const sim::NavGraph g = sim::buildNavGraph(h.scene, cfg);
    EXPECT_EQ(g.componentCount(), 1) << "seed " << seed;
    std::set<int> rooms;
    for (const auto& n : g.nodes()) rooms.insert(n.room);
    for (const auto& r : h.plan.rooms) EXPECT_TRUE(rooms.count(r.index)) << "seed " << seed << ": " << r.name;
  }
}

TEST(CatalogFurniture, NamesColoursAsTheFurnitureColoursAre) {
  EXPECT_EQ(nearestColorName({0.45f, 0.29f, 0.16f}), "brown");
  EXPECT_EQ(nearestColorName({0.95f, 0.95f, 0.95f}), "white");
  EXPECT_EQ(nearestColorName({0.1f, 0.1f, 0.1f}), "black");
  EXPECT_EQ(nearestColorName({0.2f, 0.3f, 0.7f}), "blue");
}

TEST(CatalogFurniture, NoCatalogSaysWhatToInstall) {
  try {
    CatalogFurniture c{assets::FurnitureCatalog{}};
    FAIL() << "an empty catalog was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install sweethome3d sweethome3d-furniture"), std::string::npos)
        << e.what();
  }
}
