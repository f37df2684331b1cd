// Every kind of bad input gives an emnav::Error naming the file (and `emnav info` exits 1
// with one line on stderr); recoverable problems give warnings that say how to fix them.
#include "assets/core/error.h"
#include "assets/importer.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

// A unit-less OBJ box of the given size (y-up, as OBJ files are read by default).
std::string objBox(float sx, float sy, float sz) {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string(i & 1 ? sx : 0) + " " + std::to_string(i & 2 ? sy : 0) + " " +
         std::to_string(i & 4 ? sz : 0) + "\n";
  s += "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
  return s;
}

std::string loadError(const fs::path& p, const assets::ImportOptions& o = {}) {
  try {
    assets::loadScene(p, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expectCliError(const fs::path& file, const fs::path& dir, const std::string& cause) {
  const auto r = testkit::runEmnav("info '" + file.string() + "'", dir);
  EXPECT_EQ(r.code, 1) << file << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(cause), std::string::npos) << r.err;
}

}  // namespace

TEST(AssetErrors, MissingFile) {
  const auto dir = testkit::scratchDir("err_missing");
  const auto p = dir / "nowhere.glb";
  const std::string e = loadError(p);
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  expectCliError(p, dir, "no such file");
}

TEST(AssetErrors, CorruptFiles) {
  const auto dir = testkit::scratchDir("err_corrupt");
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += char((i * 7919 + 13) % 256);
  for (const char* name : {"x.obj", "x.glb", "x.ply", "x.fbx"}) {
    const auto p = dir / name;
    testkit::writeText(p, garbage);
    const std::string e = loadError(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << name << ": " << e;
    // The CLI loads libtorch at start-up (~1 s on a busy machine): check it on two.
    if (p.extension() == ".obj" || p.extension() == ".glb") expectCliError(p, dir, p.string());
  }
  // A glTF whose JSON is cut short: assimp's message is passed on.
  testkit::writeText(dir / "cut.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  EXPECT_NE(loadError(dir / "cut.gltf").find("cannot read"), std::string::npos);
  expectCliError(dir / "cut.gltf", dir, "cannot read");
}

TEST(AssetErrors, NoTriangles) {
  const auto dir = testkit::scratchDir("err_notri");
  testkit::writeText(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\n");
  testkit::writeText(dir / "vertices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  testkit::writeText(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
  for (const char* name : {"points.obj", "vertices.obj", "lines.obj"}) {
    const std::string e = loadError(dir / name);
    EXPECT_NE(e.find((dir / name).string()), std::string::npos) << e;
    EXPECT_TRUE(e.find("no triangles") != std::string::npos || e.find("cannot read") != std::string::npos) << e;
    if (std::string(name) == "points.obj") expectCliError(dir / name, dir, (dir / name).string());
  }
}

TEST(AssetErrors, NonFiniteVertices) {
  const auto dir = testkit::scratchDir("err_nan");
  testkit::writeText(dir / "nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  testkit::writeText(dir / "inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const char* name : {"nan.obj", "inf.obj"}) {
    const std::string e = loadError(dir / name);
    EXPECT_NE(e.find((dir / name).string()), std::string::npos) << e;
    EXPECT_NE(e.find("not finite"), std::string::npos) << e;
    expectCliError(dir / name, dir, "not finite");
  }
}

TEST(AssetErrors, AbsurdSizeIsAnErrorWithTheFix) {
  const auto dir = testkit::scratchDir("err_size");
  testkit::writeText(dir / "huge.obj", objBox(12000, 3000, 9000));  // a 12 m house in millimetres
  const std::string e = loadError(dir / "huge.obj");
  EXPECT_NE(e.find("10 km"), std::string::npos) << e;
  EXPECT_NE(e.find("--scale 0.001"), std::string::npos) << e;
  expectCliError(dir / "huge.obj", dir, "10 km");
  assets::ImportOptions o;
  o.scale = 0.001f;
  std::vector<std::string> w;
  const auto s = assets::loadScene(dir / "huge.obj", o, &w);
  EXPECT_NEAR(s.bounds().size().x(), 12.0f, 1e-3f);
  EXPECT_TRUE(w.empty());
}

TEST(AssetErrors, CentimetresWarnWithTheFix) {
  const auto dir = testkit::scratchDir("err_cm");
  testkit::writeText(dir / "cm.obj", objBox(800, 250, 600));  // 8 x 6 x 2.5 m in centimetres
  std::vector<std::string> w;
  const auto s = assets::loadScene(dir / "cm.obj", {}, &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("looks like centimetres; pass --scale 0.01"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find((dir / "cm.obj").string()), std::string::npos) << w[0];
  // y-up OBJ: the file's y (250) is emnav's z.
  EXPECT_NEAR(s.bounds().size().z(), 250.0f, 1e-3f);
  const auto r = testkit::runEmnav("info '" + (dir / "cm.obj").string() + "'", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--scale 0.01"), std::string::npos) << r.err;
  // With the fix, no warning and a house-sized box.
  const auto fixed = testkit::runEmnav("info --scale 0.01 --json '" + (dir / "cm.obj").string() + "'", dir);
  EXPECT_EQ(fixed.code, 0);
  EXPECT_NE(fixed.out.find("\"warnings\": []"), std::string::npos) << fixed.out;
  // A tiny scene warns too.
  testkit::writeText(dir / "tiny.obj", objBox(0.008f, 0.0025f, 0.006f));
  w.clear();
  assets::loadScene(dir / "tiny.obj", {}, &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("--scale 1000"), std::string::npos) << w[0];
}

TEST(AssetErrors, UnreadableTextureFallsBackToTheMaterialColour) {
  const auto dir = testkit::scratchDir("err_tex");
  testkit::writeText(dir / "t.mtl",
                     "newmtl missing\nKd 0.2 0.4 0.6\nmap_Kd nothere.png\n"
                     "newmtl broken\nKd 0.7 0.1 0.1\nmap_Kd broken.png\n");
  testkit::writeText(dir / "broken.png", "this is not a png");
  testkit::writeText(dir / "t.obj",
                     "mtllib t.mtl\nv 0 0 0\nv 4 0 0\nv 4 0 -3\nv 0 0 -3\nv 0 2 0\nv 4 2 0\n"
                     "vt 0 0\nvt 1 0\nvt 1 1\n"
                     "g floor\nusemtl missing\nf 1/1 2/2 3/3\nf 1/1 3/3 4/1\n"
                     "g wall\nusemtl broken\nf 1/1 5/2 6/3\nf 1/1 6/3 2/2\n");
  std::vector<std::string> w;
  const auto s = assets::loadScene(dir / "t.obj", {}, &w);
  ASSERT_EQ(w.size(), 2u);
  std::sort(w.begin(), w.end());
  EXPECT_NE(w[0].find("broken.png"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("nothere.png"), std::string::npos) << w[1];
  for (const auto& x : w) {
    EXPECT_NE(x.find((dir / "t.obj").string()), std::string::npos) << x;
    EXPECT_NE(x.find("using the material colour"), std::string::npos) << x;
  }
  EXPECT_TRUE(s.textures.empty());
  ASSERT_EQ(s.triangleCount(), 4u);
  for (std::size_t t = 0; t < 4; ++t) {
    const auto& m = s.materials[std::size_t(s.triangle_material[t])];
    EXPECT_EQ(m.texture, -1);
    const assets::Vec3 expect = m.name == "missing" ? assets::Vec3(0.2f, 0.4f, 0.6f) : assets::Vec3(0.7f, 0.1f, 0.1f);
    EXPECT_LT((m.diffuse - expect).norm(), 1e-5f) << m.name;
  }
  const auto r = testkit::runEmnav("info '" + (dir / "t.obj").string() + "'", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("nothere.png"), std::string::npos) << r.err;
}

TEST(AssetErrors, UsageErrorsExit2) {
  const auto dir = testkit::scratchDir("err_usage");
  EXPECT_EQ(testkit::runEmnav("info", dir).code, 2);
  testkit::writeText(dir / "b.obj", objBox(4, 2.5f, 3));
  EXPECT_EQ(testkit::runEmnav("info --up x '" + (dir / "b.obj").string() + "'", dir).code, 2);
  EXPECT_EQ(testkit::runEmnav("info --scale -1 '" + (dir / "b.obj").string() + "'", dir).code, 2);
  const auto ok = testkit::runEmnav("info '" + (dir / "b.obj").string() + "'", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("triangles  12"), std::string::npos) << ok.out;
}

// assimp 5.2 has no IFC4 schema: an IFC4 file is refused before assimp, in one line that says
// what to do, instead of assimp's message about one entity's field.
TEST(ImportErrors, AnIfc4FileSaysToExportIfc2x3) {
  const fs::path dir = testkit::scratchDir("ifc4");
  const fs::path f = dir / "house.ifc";
  testkit::writeText(
      f,
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('ViewDefinition [ReferenceView]'),'2;1');\n"
      "FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n#1=IFCPROJECT('0aaaaaaaaaaaaaaaaaaaaa',$,'p',$,$,$,$,$,$);\n"
      "ENDSEC;\nEND-ISO-10303-21;\n");
  EXPECT_EQ(loadError(f), f.string() +
                              ": an IFC4 file, which assimp 5.2 cannot read (it reads IFC2x and IFC2x3): export the "
                              "model as IFC2x3 from the BIM tool that made it");
  const testkit::RunResult r = testkit::runEmnav("import " + f.string() + " --out " + (dir / "h" / "x").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "h" / "x"));
  fs::remove_all(dir);
}
