// Saving a scene and loading it back keeps geometry, materials, textures, objects and
// regions, in every format emnav writes; a y-up GLB and a z-up OBJ of one scene render the
// same depth image.
#include "assets/core/error.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/semantics.h"
#include "render/panorama.h"
#include "render/renderer.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace emnav;
using assets::Vec3;

namespace {

struct ObjectSummary {
  std::string category;
  std::size_t triangles = 0;
  assets::Aabb bounds;
  Vec3 colour = Vec3::Zero();  // mean diffuse over its triangles
};

std::map<std::string, ObjectSummary> summarise(const assets::Scene& s) {
  std::map<std::string, ObjectSummary> m;
  for (std::size_t t = 0; t < s.triangleCount(); ++t) {
    const int o = s.triangle_object[t];
    if (o <= 0) continue;
    auto& e = m[s.objects[std::size_t(o - 1)].name];
    e.category = s.categories[std::size_t(s.objects[std::size_t(o - 1)].category)];
    e.triangles++;
    e.colour += s.materials[std::size_t(s.triangle_material[t])].diffuse;
    for (int k = 0; k < 3; ++k) e.bounds.extend(s.positions[std::size_t(s.triangles[t][k])]);
  }
  for (auto& [name, e] : m) e.colour /= float(e.triangles);
  return m;
}

void expectSameScene(const assets::Scene& a, const assets::Scene& b, float colour_tol, bool textures) {
  ASSERT_EQ(a.triangleCount(), b.triangleCount());
  const auto sa = summarise(a), sb = summarise(b);
  ASSERT_EQ(sa.size(), sb.size());
  for (const auto& [name, ea] : sa) {
    auto it = sb.find(name);
    ASSERT_NE(it, sb.end()) << "object " << name << " lost";
    const auto& eb = it->second;
    EXPECT_EQ(ea.category, eb.category) << name;
    EXPECT_EQ(ea.triangles, eb.triangles) << name;
    EXPECT_TRUE(ea.bounds.min.isApprox(eb.bounds.min, 1e-4f) || (ea.bounds.min - eb.bounds.min).norm() < 1e-4f)
        << name << " min " << ea.bounds.min.transpose() << " vs " << eb.bounds.min.transpose();
    EXPECT_LT((ea.bounds.max - eb.bounds.max).norm(), 1e-4f) << name;
    EXPECT_LT((ea.colour - eb.colour).cwiseAbs().maxCoeff(), colour_tol) << name;
  }
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].label, b.regions[i].label);
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    EXPECT_NEAR(a.regions[i].area(), b.regions[i].area(), 1e-4f);
  }
  // Triangles keep their rooms: count triangles per region.
  std::map<int, int> ra, rb;
  for (int r : a.triangle_region) ra[r]++;
  for (int r : b.triangle_region) rb[r]++;
  EXPECT_EQ(ra, rb);
  if (textures) {
    ASSERT_EQ(a.textures.size(), b.textures.size());
    for (std::size_t i = 0; i < a.textures.size(); ++i) {
      EXPECT_EQ(a.textures[i].width, b.textures[i].width);
      EXPECT_EQ(a.textures[i].height, b.textures[i].height);
      EXPECT_EQ(a.textures[i].texels, b.textures[i].texels);
    }
  }
}

render::Frame renderView(const assets::Scene& s, const render::CameraPose& pose, unsigned outputs) {
  auto r = render::makeRenderer(std::make_shared<const assets::Scene>(s), {"embree", 1});
  render::Frame f;
  render::RenderOptions o;
  o.outputs = outputs;
  r->render(pose, render::Intrinsics{96, 72, float(M_PI) / 3}, o, f);
  return f;
}

}  // namespace

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, KeepsObjectsCategoriesRegionsMaterials) {
  const std::string ext = GetParam();
  const auto dir = testkit::scratchDir("roundtrip" + ext.substr(1));
  const assets::Scene original = testkit::twoRoomScene();
  const auto path = dir / ("two_rooms" + ext);
  assets::saveScene(original, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  ASSERT_TRUE(std::filesystem::exists(assets::sidecarPath(path)));
  // No temporary left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  std::vector<std::string> warnings;
  const assets::Scene loaded = assets::loadScene(path, {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // PLY carries colours per vertex (quantised to 1/31) and no textures.
  const bool ply = ext == ".ply";
  expectSameScene(original, loaded, ply ? 0.02f : 1e-5f, !ply);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values(".glb", ".gltf", ".obj", ".ply"),
                         [](const auto& info) { return std::string(info.param).substr(1); });

TEST(RoundTrip, GlbTexturesRenderTheSame) {
  // The floor's checker texture must come back with the same orientation (glTF flips v).
  const auto dir = testkit::scratchDir("roundtrip_tex");
  const assets::Scene original = testkit::twoRoomScene();
  assets::saveScene(original, dir / "t.glb");
  const assets::Scene loaded = assets::loadScene(dir / "t.glb");
  const render::CameraPose pose{Vec3(2.5f, 1.5f, 1.6f), float(M_PI) / 2, -float(M_PI) / 4};
  const auto a = renderView(original, pose, render::kRGB | render::kDepth);
  const auto b = renderView(loaded, pose, render::kRGB | render::kDepth);
  int differ = 0, floor_pixels = 0;
  for (int y = 0; y < a.rgb.height; ++y)
    for (int x = 0; x < a.rgb.width; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb.at(x, y, c)) - int(b.rgb.at(x, y, c))));
      differ += d > 2;
      floor_pixels += a.rgb.at(x, y, 0) > 150;  // the bright checker squares are visible
    }
  EXPECT_GT(floor_pixels, 100);
  EXPECT_LE(differ, a.rgb.width * a.rgb.height / 200) << "pixels whose colour changed after save+load";
}

TEST(RoundTrip, NodeNamesGiveObjectsWithoutSidecar) {
  const auto dir = testkit::scratchDir("roundtrip_nodes");
  assets::saveScene(testkit::twoRoomScene(), dir / "n.glb", /*with_sidecar=*/false);
  EXPECT_FALSE(std::filesystem::exists(dir / "n.glb.semantics.json"));
  const assets::Scene s = assets::loadScene(dir / "n.glb");
  std::map<std::string, int> cats;
  for (const auto& o : s.objects) cats[s.categories[std::size_t(o.category)]]++;
  const std::map<std::string, int> expect = {{"wall", 2}, {"floor", 1}, {"bed", 1}, {"table", 1}, {"chair", 2}};
  EXPECT_EQ(cats, expect);
  EXPECT_TRUE(s.regions.empty());  // regions come only from a sidecar
  for (int r : s.triangle_region) EXPECT_EQ(r, -1);
}

TEST(RoundTrip, YUpGlbAndZUpObjRenderTheSameDepth) {
  const auto dir = testkit::scratchDir("roundtrip_axes");
  const assets::Scene original = testkit::twoRoomScene();
  assets::saveScene(original, dir / "y_up.glb", false);  // glTF is y-up: the writer rotates
  assets::ExportOptions zo;
  zo.up = "z";
  zo.with_sidecar = false;
  assets::saveScene(original, dir / "z_up.obj", zo);
  const assets::Scene from_glb = assets::loadScene(dir / "y_up.glb");
  assets::ImportOptions zi;
  zi.up = "z";
  const assets::Scene from_obj = assets::loadScene(dir / "z_up.obj", zi);
  // The files really differ in their axes: read as the other convention, height becomes depth.
  assets::ImportOptions wrong;
  wrong.up = "z";
  const assets::Aabb raw = assets::loadScene(dir / "y_up.glb", wrong).bounds();
  EXPECT_NEAR(raw.size().z(), 3.0f, 1e-4f);  // the rooms' 3 m depth (y) is the file's up axis
  EXPECT_NEAR(from_glb.bounds().size().z(), 2.5f, 1e-4f);
  EXPECT_NEAR(from_obj.bounds().size().z(), 2.5f, 1e-4f);

  int compared = 0;
  for (int view : {0, 3, 13, 16, 19, 22, 28}) {
    const render::CameraPose pose{Vec3(2.0f, 1.5f, 1.5f), render::viewHeading(view), render::viewElevation(view)};
    const auto a = renderView(from_glb, pose, render::kDepth);
    const auto b = renderView(from_obj, pose, render::kDepth);
    const auto c = renderView(original, pose, render::kDepth);
    for (std::size_t i = 0; i < a.depth.data.size(); ++i) {
      ASSERT_GT(a.depth.data[i], 0.0f) << "view " << view << " pixel " << i << " hit nothing";
      ASSERT_NEAR(a.depth.data[i], b.depth.data[i], 1e-4f) << "view " << view << " pixel " << i;
      ASSERT_NEAR(a.depth.data[i], c.depth.data[i], 1e-4f) << "view " << view << " pixel " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 7 * 96 * 72);
}

TEST(RoundTrip, SaveIsAtomicAndRejectsUnknownFormats) {
  const auto dir = testkit::scratchDir("roundtrip_atomic");
  EXPECT_THROW(assets::saveScene(testkit::twoRoomScene(), dir / "x.fbx"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.fbx"));
  assets::Scene empty;
  EXPECT_THROW(assets::saveScene(empty, dir / "e.glb"), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}
