// Meshes nobody on the project made: the FZK-Haus IFC (a real two-storey house, Debian's
// assimp-testmodels), Sweet Home 3D furniture (sweethome3d-furniture, OBJ+MTL), and assimp's
// glTF/FBX/COLLADA samples. Skipped with a message when the packages are not installed
// (tools/install-deps.sh --test installs them).
#include "assets/core/error.h"
#include "assets/importer.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>

using namespace emnav;
namespace fs = std::filesystem;

namespace {
const fs::path kModels = "/usr/share/assimp/models";
const fs::path kFzk = kModels / "IFC/AC14-FZK-Haus.ifc";
const fs::path kSh3d = "/usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f";

std::map<std::string, int> categoryCounts(const assets::Scene& s) {
  std::map<std::string, int> m;
  for (const auto& o : s.objects) m[s.categories[std::size_t(o.category)]]++;
  return m;
}
}  // namespace

TEST(RealMeshes, FzkHausIsAHouseInMetres) {
  if (!fs::exists(kFzk)) GTEST_SKIP() << kFzk << " absent: apt-get install assimp-testmodels";
  std::vector<std::string> warnings;
  const assets::Scene s = assets::loadScene(kFzk, {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_GT(s.triangleCount(), 1000u);
  const assets::Aabb b = s.bounds();
  // The house with its site: ~12 x 10 m of building on an 18 x 16 m plot, ground floor at
  // z = 0, upper storey and roof to ~6.3 m: IFC (z-up) -> assimp (y-up) -> emnav (z-up).
  EXPECT_GT(b.size().x(), 8.0f);
  EXPECT_LT(b.size().x(), 25.0f);
  EXPECT_GT(b.size().y(), 8.0f);
  EXPECT_LT(b.size().y(), 25.0f);
  EXPECT_GT(b.max.z(), 5.0f);  // two storeys and a roof
  EXPECT_LT(b.max.z(), 10.0f);
  EXPECT_GT(b.min.z(), -2.0f);  // foundations just below ground
  EXPECT_LT(b.min.z(), 0.5f);
  const auto cats = categoryCounts(s);
  for (const char* c : {"wall", "slab", "door", "window", "stairs"})
    EXPECT_GT(cats.count(c) ? cats.at(c) : 0, 0) << "no " << c << " among the IFC objects";
  // Its furnishing elements are what their German names say (Doppelbett, Sessel, Kamin).
  for (const char* c : {"bed", "armchair", "fireplace", "kitchen cabinet", "washbasin"})
    EXPECT_GT(cats.count(c) ? cats.at(c) : 0, 0) << "no " << c << " among the IFC objects";
  EXPECT_GE(cats.at("wall"), 10);
  // Walls stand up: their bounding boxes are taller than thick.
  int upright = 0, walls = 0;
  for (const auto& o : s.objects)
    if (s.categories[std::size_t(o.category)] == "wall") {
      ++walls;
      upright += o.bounds.size().z() > std::min(o.bounds.size().x(), o.bounds.size().y());
    }
  EXPECT_EQ(upright, walls);
  // And `emnav info` describes it.
  const auto dir = testkit::scratchDir("real_fzk");
  const auto r = testkit::runEmnav("info --json '" + kFzk.string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"wall\": "), std::string::npos);
}

TEST(RealMeshes, SweetHome3dFurnitureHasCatalogProportions) {
  if (!fs::exists(kSh3d)) GTEST_SKIP() << kSh3d << " absent: apt-get install sweethome3d-furniture";
  const auto dir = testkit::scratchDir("real_sh3d");
  const std::string cmd = "cd '" + dir.string() + "' && unzip -q -o '" + kSh3d.string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "cannot unzip " << kSh3d << " (is unzip installed?)";
  // The catalog gives each model's width (x), depth (y) and height (z) in centimetres; the
  // importer must produce the same proportions (OBJ is y-up: height is the file's y). A
  // wrong axis swaps height and depth (ratios off by 2-3x); the catalog's boxes are
  // approximate (bedding overhangs), hence 15 %.
  std::ifstream props(dir / "PluginFurnitureCatalog.properties");
  ASSERT_TRUE(props) << "no catalog in " << kSh3d;
  std::map<int, std::map<std::string, std::string>> items;
  const std::regex line(R"(^(model|width|depth|height|modelRotation|name)#(\d+)=(.*)$)");
  for (std::string l; std::getline(props, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) items[std::stoi(m[2])][m[1]] = m[3];
  }
  int tested = 0;
  for (const auto& [id, it] : items) {
    if (tested >= 4) break;
    if (it.count("modelRotation") || !it.count("model") || !it.count("height")) continue;
    const fs::path model = dir / it.at("model").substr(1);
    if (model.extension() != ".obj" || !fs::exists(model)) continue;
    assets::ImportOptions o;
    o.scale = 0.01f;  // centimetres
    o.log_warnings = false;
    std::vector<std::string> w;
    const assets::Scene s = assets::loadScene(model, o, &w);
    const assets::Vec3 size = s.bounds().size();
    const float wd = std::stof(it.at("width")), dp = std::stof(it.at("depth")), ht = std::stof(it.at("height"));
    EXPECT_GT(s.triangleCount(), 100u) << model;
    EXPECT_NEAR(size.x() / size.z(), wd / ht, 0.15f * wd / ht) << model << " (" << it.at("name") << ")";
    EXPECT_NEAR(size.y() / size.z(), dp / ht, 0.15f * dp / ht) << model << " (" << it.at("name") << ")";
    EXPECT_FALSE(s.objects.empty());
    ++tested;
  }
  EXPECT_GE(tested, 4);
  // A textured one: both JPEG textures load.
  const fs::path textured = dir / "blendswap-cc-0/bedWithTexture/bedWithTexture.obj";
  if (fs::exists(textured)) {
    std::vector<std::string> w;
    const assets::Scene s = assets::loadScene(textured, {}, &w);
    EXPECT_TRUE(w.empty()) << w.front();
    EXPECT_EQ(s.textures.size(), 2u);
    for (const auto& t : s.textures) EXPECT_GT(t.width * t.height, 64 * 64) << t.source;
  }
  fs::remove_all(dir);
}

TEST(RealMeshes, AssimpSamples) {
  if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " absent: apt-get install assimp-testmodels";
  // Embedded textures: GLB buffer view, glTF data URI, FBX embedded image.
  for (const char* f :
       {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf",
        "glTF2/BoxTextured-glTF/BoxTextured.gltf", "FBX/box_orphant_embedded_texture.fbx", "Collada/duck.dae"}) {
    if (!fs::exists(kModels / f)) continue;
    std::vector<std::string> w;
    const assets::Scene s = assets::loadScene(kModels / f, {}, &w);
    EXPECT_EQ(s.textures.size(), 1u) << f;
    EXPECT_GT(s.triangleCount(), 0u) << f;
    for (const auto& x : w) EXPECT_EQ(x.find("texture"), std::string::npos) << x;
  }
  // The glTF box is a 1 m cube centred at the origin.
  const auto box = assets::loadScene(kModels / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  EXPECT_LT((box.bounds().size() - assets::Vec3(1, 1, 1)).norm(), 1e-4f);
  // Broken samples give errors naming the file.
  struct Bad {
    const char* file;
    const char* cause;
  };
  for (const Bad& b : {Bad{"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite"},
                       Bad{"glTF2/MissingBin/BoxTextured.gltf", "cannot read"},
                       Bad{"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", "cannot read"}}) {
    const fs::path p = kModels / b.file;
    if (!fs::exists(p)) continue;
    try {
      assets::loadScene(p);
      ADD_FAILURE() << p << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.cause), std::string::npos) << e.what();
    }
  }
}
