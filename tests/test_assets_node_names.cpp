// Categories from node names, and the unique node names the exporter writes.
#include "assets/furniture_categories.h"
#include "assets/node_names.h"
#include "assets/scene_builder.h"

#include <gtest/gtest.h>

#include <algorithm>

using emnav::assets::categoryFromNodeName;

namespace {

// Each node name and the category it must give.
void expectCategories(std::initializer_list<std::pair<const char*, const char*>> cases) {
  for (const auto& [name, category] : cases) EXPECT_EQ(categoryFromNodeName(name), category) << name;
}

}  // namespace

TEST(NodeNames, CommonExporterNames) {
  expectCategories({{"Chair_03", "chair"},
                    {"chair.001", "chair"},
                    {"Chair 3", "chair"},
                    {"chair3", "chair"},
                    {"DiningTable-12", "dining_table"},
                    {"office_chair_2", "office_chair"},
                    {"Sofa_primitive0", "sofa"},
                    {"Lamp_mesh", "lamp"},
                    {"bed_0", "bed"},
                    {"TV", "tv"}});
}

TEST(NodeNames, GenericNamesCarryNoCategory) {
  for (const char* n : {"", "Mesh", "Mesh.003", "Object_12", "defaultobject", "RootNode", "Scene", "g0",
                        "IfcMappedItem", "$RelAggregates", "<PLYRoot>", "Chair_$AssimpFbx$_Translation",
                        "IfcBuildingStorey_Erdgeschoss_0Gb5ITmg97$OsGqw2Qtu2W"})
    EXPECT_EQ(categoryFromNodeName(n), "") << n;
}

TEST(NodeNames, IfcClasses) {
  expectCategories({{"IfcWallStandardCase_Wand-Ext-ERDG-1_3rPX_Juz59peXXY6wDJl18", "wall"},
                    {"IfcSlab_Bodenplatte_1pPHnf7cXCpPsNEnQf8_6B", "slab"},
                    {"IfcDoor_Haustuer_2jTRqchjf7oB0yhQ6462T0", "door"},
                    {"IfcWindow_OG-Fenster-1_2ACmFFQhT1Ouf0x4YRUh9m", "window"},
                    // A furnishing element is what its name says, else generic furniture (#18).
                    {"IfcFurnishingElement_Doppelbett_3CF666a3P6svf9FiTvqQHX", "bed"},
                    {"IfcFurnishingElement_Buerostuhl_0fWxEqVqz4Hf9YMRmwBm1y", "chair"},
                    {"IfcFurnishingElement_Waschbecken-2_1dDHWdmOfBdxSXZP82C8_A", "washbasin"},
                    {"IfcFurnishingElement_Laufband_2xGkRbrIf7xQB6pDMSKVbd", "exercise machine"},
                    {"IfcFurnishingElement_Gartenzwerg_2xGkRbrIf7xQB6pDMSKVbe", "furniture"},
                    {"IfcStair_Wendeltreppe_38a9vdh9bF5Qg28GWyHhlr", "stairs"}});
}

TEST(NodeNames, FurnitureNamesInEnglishAndGerman) {
  const std::pair<const char*, const char*> cases[] = {{"Doppelbett", "bed"},
                                                       {"Sessel", "armchair"},
                                                       {"Badewanne", "bathtub"},
                                                       {"Duschwanne", "shower"},
                                                       {"Kuechenschrank-3", "kitchen cabinet"},
                                                       {"Kuechenschra...", "kitchen cabinet"},  // cut short
                                                       {"Sch...", ""},  // too short to say which
                                                       {"Washbasin with cabinet", "washbasin"},
                                                       {"Kitchen sink", "sink"},
                                                       {"Fitted bath", "bathtub"},
                                                       {"Dishwasher", "dishwasher"},
                                                       {"Clothes washer", "washing machine"},
                                                       {"Cheminée", "fireplace"},
                                                       {"Office Chair 2", "chair"},
                                                       {"Kühlschrank", "fridge"},
                                                       {"Laufband", "exercise machine"},
                                                       {"Gartenzwerg", ""},
                                                       {"", ""}};
  for (const auto& [name, category] : cases)
    EXPECT_EQ(emnav::assets::furnitureCategoryFromName(name), category) << name;
  // Every answer is a category emnav knows.
  const auto& known = emnav::assets::furnitureCategoryNames();
  for (const char* n : {"Doppelbett", "Sessel", "Badewanne", "WC", "Herd", "Teppich", "Garderobe"})
    EXPECT_NE(std::find(known.begin(), known.end(), emnav::assets::furnitureCategoryFromName(n)), known.end()) << n;
}

TEST(NodeNames, ExportNamesAreUniqueAndStable) {
  using namespace emnav::assets;
  SceneBuilder b;
  const int m = b.addMaterial("m", Vec3(1, 1, 1));
  b.box(Vec3(0, 0, 0), Vec3(1, 1, 1), m, b.addObject("chair", "chair"));
  b.box(Vec3(2, 0, 0), Vec3(3, 1, 1), m, b.addObject("chair", "chair"));
  b.box(Vec3(4, 0, 0), Vec3(5, 1, 1), m, b.addObject("", "table"));
  b.box(Vec3(6, 0, 0), Vec3(7, 1, 1), m, b.addObject("big sofa", "sofa"));
  const auto names = exportNodeNames(b.build());
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "chair");
  EXPECT_EQ(names[1], "chair_2");
  EXPECT_EQ(names[2], "table_3");
  EXPECT_EQ(names[3], "big_sofa");
  // And they map back to the categories.
  EXPECT_EQ(categoryFromNodeName(names[1]), "chair");
  EXPECT_EQ(categoryFromNodeName(names[2]), "table");
}
