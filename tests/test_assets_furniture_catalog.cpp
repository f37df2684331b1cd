// Sweet Home 3D furniture catalogs (assets/furniture_catalog.h): the properties format on text
// written for it (escapes, continued lines, comments, separators), what is kept and left out,
// errors naming the file and the model; then Debian's real catalogs when installed: every
// library read and hashed, the categories the generator furnishes with, and models that load.
#include "assets/core/error.h"
#include "assets/furniture_catalog.h"
#include "assets/zip_archive.h"
#include "assets/zip_models.h"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <set>

using namespace emnav;
using namespace emnav::assets;
namespace fs = std::filesystem;

namespace {

const char* kText = R"(# a catalog written for this test
! another comment
id=Test#Catalog
name=Test catalog
version=2.5

id#1=Test#bed160
name#1=Double bed
category#1=Bedroom
model#1=/test/bed.obj
width#1=160
depth#1=210
height#1=80.5
creator#1=Someone

id#2=Test#door
name#2=Door
model#2=/test/door.obj
width#2=90
depth#2=10
height#2=210
doorOrWindow#2=true

id#3 = Test#schrank
name#3 : Kleiderschrank \
         gross
model#3=test/wardrobe.obj
width#3=120
depth#3=60
height#3=200
modelRotation#3=0 0 1 0 1 0 -1 0 0

id#4=Test#tree
name#4=Christmas tree
model#4=/test/tree.obj
width#4=50
depth#4=50
height#4=120

id#5=Test#armchair2
name#5=Fauteuil bergère \u00e9l\u00e9gant
model#5=/test/fauteuil.obj
width#5=70
depth#5=80
height#5=90

id#6=Test#stair
name#6=Staircase
model#6=/test/stair.obj
width#6=90
depth#6=300
height#6=280
staircaseCutOutShape#6=M0,0 L1,0 L1,1 L0,1 z
)";

std::string errorOf(const std::string& text) {
  try {
    parseCatalogProperties(text, 0, "cat.properties");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FurnitureCatalog, PropertiesAreReadAsJavaWritesThemAndOnlyFurnitureIsKept) {
  const auto models = parseCatalogProperties(kText, 3, "test.properties");
  // The door and the staircase are no furniture; the tree names no category.
  ASSERT_EQ(models.size(), 3u);
  EXPECT_EQ(models[2].category, "armchair");
  EXPECT_EQ(models[0].id, "Test#bed160");
  EXPECT_EQ(models[0].category, "bed");
  EXPECT_EQ(models[0].entry, "test/bed.obj");  // the leading slash dropped
  EXPECT_FLOAT_EQ(models[0].width, 1.60f);
  EXPECT_FLOAT_EQ(models[0].depth, 2.10f);
  EXPECT_FLOAT_EQ(models[0].height, 0.805f);
  EXPECT_EQ(models[0].creator, "Someone");
  EXPECT_EQ(models[0].library, 3);
  // "key = value" and "key : value", a value continued on the next line, German names.
  EXPECT_EQ(models[1].id, "Test#schrank");
  EXPECT_EQ(models[1].name, "Kleiderschrank gross");
  EXPECT_EQ(models[1].category, "wardrobe");
  EXPECT_FLOAT_EQ(models[1].model_rotation[2], 1.0f);
  EXPECT_FLOAT_EQ(models[1].model_rotation[6], -1.0f);
}

TEST(FurnitureCatalog, UnicodeEscapesBecomeUtf8AndTheIdNamesWhatTheNameDoesNot) {
  const std::string text =
      "id#1=X#armchair\nname#1=Fauteuil \\u00e9l\\u00e9gant\nmodel#1=a.obj\nwidth#1=70\ndepth#1=80\nheight#1=90\n";
  const auto models = parseCatalogProperties(text, 0, "x");
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(models[0].name, "Fauteuil \xc3\xa9l\xc3\xa9gant");
  EXPECT_EQ(models[0].category, "armchair");  // from the id: "Fauteuil" names nothing emnav knows
}

TEST(FurnitureCatalog, BadEntriesNameTheFileTheModelAndTheField) {
  EXPECT_EQ(errorOf("id#1=a#b\nname#1=Bed\nwidth#1=1\ndepth#1=1\nheight#1=1\n"),
            "cat.properties: model 1 ('Bed'): has no model entry (model#1)");
  EXPECT_EQ(errorOf("id#1=a#b\nname#1=Bed\nmodel#1=m.obj\nwidth#1=wide\ndepth#1=1\nheight#1=1\n"),
            "cat.properties: model 1 ('Bed'): width#1 is not a positive number: 'wide'");
  EXPECT_EQ(errorOf("id#1=a#b\nname#1=Bed\nmodel#1=m.obj\nwidth#1=1\ndepth#1=-3\nheight#1=1\n"),
            "cat.properties: model 1 ('Bed'): depth#1 is not a positive number: '-3'");
  EXPECT_EQ(errorOf("id#1=a#b\nname#1=Bed\nmodel#1=m.obj\nwidth#1=1\ndepth#1=1\nheight#1=1\nmodelRotation#1=1 0\n"),
            "cat.properties: model 1 ('Bed'): modelRotation#1 is not 9 numbers: '1 0'");
}

TEST(FurnitureCatalog, DebiansCatalogsFurnishEveryRoomTypesDefiningPieces) {
  const auto paths = defaultFurnitureLibraries();
  if (paths.size() < 2) GTEST_SKIP() << "Debian's catalogs absent: apt-get install sweethome3d sweethome3d-furniture";
  const FurnitureCatalog cat = loadFurnitureCatalog(paths);
  ASSERT_EQ(cat.libraries.size(), paths.size());
  for (const auto& lib : cat.libraries) {
    EXPECT_EQ(lib.hash.size(), 16u) << lib.path;
    EXPECT_NE(lib.version, "unknown") << lib.path;
    EXPECT_FALSE(lib.name.empty()) << lib.path;
  }
  EXPECT_GT(cat.models.size(), 150u);
  for (const char* c : {"bed", "sofa", "armchair", "chair", "dining table", "toilet", "bathtub", "wardrobe", "desk",
                        "fridge", "plant", "lamp"})
    EXPECT_GE(cat.by_category.count(c) ? cat.by_category.at(c).size() : 0u, 2u) << c;
  EXPECT_EQ(cat.by_category.count("car"), 0u);  // vehicles are left out
  // The beds load, each as a mesh of its own; a few real models assimp refuses (a face that is
  // a line), which the generator then passes over.
  std::vector<std::unique_ptr<ZipArchive>> zips;
  std::vector<const ZipArchive*> ptrs;
  for (const auto& lib : cat.libraries)
    zips.push_back(std::make_unique<ZipArchive>(lib.path)), ptrs.push_back(zips.back().get());
  ZipModels models(ptrs);
  std::size_t loaded = 0;
  const auto& beds = cat.by_category.at("bed");
  for (int i : beds) {
    std::string why;
    const auto m = models.get(cat.models[std::size_t(i)].entry, why);
    if (!m) {
      EXPECT_FALSE(why.empty());
      continue;
    }
    EXPECT_GT(m->triangles.size(), 10u) << cat.models[std::size_t(i)].id;
    ++loaded;
  }
  EXPECT_GE(loaded * 10, beds.size() * 8) << loaded << " of " << beds.size() << " beds load";
}

TEST(FurnitureCatalog, AFileThatIsNoCatalogIsAnErrorNamingIt) {
  const fs::path bad = fs::temp_directory_path() / "emnav_not_a_catalog.sh3f";
  { std::ofstream(bad) << "not a zip"; }
  EXPECT_THROW(loadFurnitureCatalog({bad}), Error);
  fs::remove(bad);
  EXPECT_TRUE(loadFurnitureCatalog({fs::temp_directory_path() / "emnav_no_such_catalog.sh3f"}).empty());
}
