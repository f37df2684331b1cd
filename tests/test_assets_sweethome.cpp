// Sweet Home 3D import on the 9 example homes inside Debian's sweethome3d jar (real homes
// nobody here made, with the default catalog's models), on a .sh3d made here, and bad input.
#include "assets/sweethome_home.h"
#include "assets/sweethome_scene.h"
#include "sim/nav/graph_audit.h"
#include "sim/nav/graph_builder.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"
#include "tests/support/error_of.h"
#include "tests/support/sweethome_examples.h"

#include <gtest/gtest.h>
#include <minizip/zip.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

fs::path writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

void writeZip(const fs::path& path, const std::map<std::string, std::string>& entries) {
  zipFile z = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
  ASSERT_NE(z, nullptr);
  for (const auto& [name, data] : entries) {
    zip_fileinfo info{};
    ASSERT_EQ(zipOpenNewFileInZip64(z, name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED, 6, 0), ZIP_OK);
    ASSERT_EQ(zipWriteInFileInZip(z, data.data(), unsigned(data.size())), ZIP_OK);
    zipCloseFileInZip(z);
  }
  zipClose(z, nullptr);
}

double centroidCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

}  // namespace

// Every example home: all rooms of Home.xml are regions with their labels, every model is
// found in the catalog, and each placed model's triangles fill the piece's box as Home.xml
// gives it (x, y, angle, width, depth, elevation, height) to 2 cm.
TEST(SweetHome, AllNineExampleHomesImport) {
  SKIP_WITHOUT_SWEETHOME3D();
  const auto homes = testkit::sweetHomeExamples();
  ASSERT_EQ(homes.size(), 9u);
  const fs::path dir = testkit::scratchDir("sh3d_examples");
  for (const auto& [name, xml] : homes) {
    SCOPED_TRACE(name);
    const fs::path file = writeFile(dir / (name + ".xml"), xml);
    std::vector<std::string> warnings;
    const assets::SweetHomeImport h = assets::loadSweetHome(file, "", &warnings);
    const assets::SweetHome parsed = assets::parseSweetHomeXml(xml, name);
    EXPECT_EQ(h.rooms_in_file, parsed.rooms.size());
    // Every room with a floor (none under 0.25 m² in these homes); the floorless ones are
    // ceilings drawn over others (the Mezzanine house's 5) or a stairwell's void.
    std::size_t floorless = 0;
    for (const auto& r : parsed.rooms) floorless += !r.floor_visible;
    EXPECT_EQ(h.rooms_floorless, floorless);
    EXPECT_EQ(h.scene.regions.size(), parsed.rooms.size() - floorless);
    EXPECT_EQ(h.models_missing, 0u);
    EXPECT_GT(h.footprints_checked, 40u);
    EXPECT_EQ(h.footprints_off, 0u) << "worst " << h.footprint_worst << " m";
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    int doors = 0, walls = 0;
    for (const auto& o : h.scene.objects) {
      doors += h.scene.categories[std::size_t(o.category)] == "door";
      walls += h.scene.categories[std::size_t(o.category)] == "wall";
    }
    EXPECT_GE(doors, 2);
    EXPECT_EQ(walls, int(parsed.walls.size()));
    EXPECT_EQ(h.levels.size(), std::max<std::size_t>(1, parsed.levels.size()));
  }
}

// The plan is not mirrored: three rooms that run clockwise on Sweet Home 3D's screen (y down)
// run clockwise seen from above in emnav's frame (z up), and labels come from the names.
TEST(SweetHome, StudioKeepsItsHandednessAndRoomNames) {
  SKIP_WITHOUT_SWEETHOME3D();
  const auto homes = testkit::sweetHomeExamples();
  const fs::path file = writeFile(testkit::scratchDir("sh3d_studio") / "Studio.xml", homes.at("Studio"));
  const assets::SweetHomeImport h = assets::loadSweetHome(file, "", nullptr);
  const assets::SweetHome parsed = assets::parseSweetHomeXml(homes.at("Studio"), "Studio");
  ASSERT_GE(parsed.rooms.size(), 3u);
  std::map<std::string, std::string> labels;
  for (const auto& r : h.scene.regions) labels[r.name] = r.label;
  EXPECT_EQ(labels["Bathroom"], "bathroom");
  EXPECT_EQ(labels["Kitchen"], "kitchen");
  EXPECT_EQ(labels["Balcony"], "balcony");
  auto planCentroid = [&](std::size_t i) {
    Eigen::Vector2d c(0, 0);
    for (const auto& p : parsed.rooms[i].points) c += p.cast<double>();
    return Eigen::Vector2d(c / double(parsed.rooms[i].points.size()));
  };
  auto sceneCentroid = [&](std::size_t i) {
    Eigen::Vector2d c(0, 0);
    for (const auto& p : h.scene.regions[i].polygon) c += p.cast<double>();
    return Eigen::Vector2d(c / double(h.scene.regions[i].polygon.size()));
  };
  const double screen = centroidCross(planCentroid(0), planCentroid(1), planCentroid(2));    // y down
  const double above = centroidCross(sceneCentroid(0), sceneCentroid(1), sceneCentroid(2));  // y up
  ASSERT_GT(std::abs(screen), 1.0);
  EXPECT_LT(screen * above, 0) << "a mirrored plan: the rooms' turn reverses";
}

// After `graph`: one component, no edge through a wall (checked against the wall triangles,
// not by the builder), and most free floor within 1 m of a node (83 % measured).
TEST(SweetHome, StudioGraphIsConnectedAndKeepsOutOfWalls) {
  SKIP_WITHOUT_SWEETHOME3D();
  const fs::path file =
      writeFile(testkit::scratchDir("sh3d_graph") / "Studio.xml", testkit::sweetHomeExamples().at("Studio"));
  const assets::Scene scene = assets::loadSweetHome(file, "", nullptr).scene;
  sim::GraphBuilderConfig cfg;
  cfg.scan = "Studio";
  const sim::NavGraph graph = sim::buildNavGraph(scene, cfg);
  const sim::GraphAudit a = sim::auditGraph(scene, graph);
  EXPECT_EQ(a.components.size(), 1u);
  EXPECT_GT(a.wall_triangles, 100u);
  EXPECT_GT(a.edges_checked, 10u);
  EXPECT_TRUE(a.crossings.empty());
  EXPECT_GT(a.freeCoverage(), 0.75);
  EXPECT_GT(a.indoor_area, 20.0);
}

// A .sh3d made here: Home.xml and a model inside the zip; a piece whose model is nowhere is
// its box, with a warning naming it.
TEST(SweetHome, Sh3dArchiveWithItsOwnModel) {
  const fs::path dir = testkit::scratchDir("sh3d_zip");
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const std::string xml =
      "<?xml version='1.0'?>\n<home version='6000' wallHeight='250'>\n"
      "<pieceOfFurniture name='Bed' model='0/cube.obj' x='200' y='100' width='140' depth='190' height='50' "
      "angle='0.5'/>\n"
      "<pieceOfFurniture name='Mystery thing' model='missing.obj' x='300' y='300' width='50' depth='50' height='80'/>\n"
      "<wall xStart='0' yStart='0' xEnd='500' yEnd='0' thickness='10'/>\n"
      "<room name='Schlafzimmer'><point x='0' y='0'/><point x='500' y='0'/><point x='500' y='400'/><point x='0' "
      "y='400'/></room>\n"
      "</home>\n";
  writeZip(dir / "flat.sh3d", {{"Home.xml", xml}, {"0/cube.obj", obj}});
  writeZip(dir / "catalog.jar", {{"README", "a catalog without the missing model"}});
  std::vector<std::string> warnings;
  const assets::SweetHomeImport h = assets::loadSweetHome(dir / "flat.sh3d", dir / "catalog.jar", &warnings);
  ASSERT_EQ(h.scene.regions.size(), 1u);
  EXPECT_EQ(h.scene.regions[0].label, "bedroom");
  EXPECT_NEAR(h.scene.regions[0].area(), 20.0f, 0.01f);
  EXPECT_EQ(h.footprints_checked, 1u);
  EXPECT_LT(h.footprint_worst, 0.005f);
  EXPECT_EQ(h.models_missing, 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Mystery thing"), std::string::npos) << warnings[0];
  std::map<std::string, std::string> category;
  for (const auto& o : h.scene.objects) category[o.name] = h.scene.categories[std::size_t(o.category)];
  EXPECT_EQ(category["Bed"], "bed");
  EXPECT_EQ(category["Mystery thing"], "furniture");  // no emnav category: a generic object
}

// Two rooms either side of a 40 cm wall with a 90 cm door: the bedroom drawn with its floor
// hidden (floorVisible='false', as users hide floors to see the plan) but a bed standing in it,
// and the door's floor through the wall's thickness, which no room's floor covers. Both are
// floor: one component with nodes in both rooms. Without the bed the hidden floor is a void.
TEST(SweetHome, AHiddenFloorUnderFurnitureAndADoorThroughAThickWallAreWalked) {
  const fs::path dir = testkit::scratchDir("sh3d_thick_wall");
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  auto home = [](bool bed) {
    return std::string("<?xml version='1.0'?>\n<home version='6000' wallHeight='250'>\n") +
           (bed ? "<pieceOfFurniture name='Bed' model='0/cube.obj' x='100' y='150' width='140' depth='190' "
                  "height='50'/>\n"
                : "") +
           "<doorOrWindow name='Door' x='320' y='150' angle='1.5707964' width='90' depth='40' height='210'/>\n"
           "<wall xStart='320' yStart='0' xEnd='320' yEnd='300' thickness='40'/>\n"
           "<room name='Bedroom' floorVisible='false'><point x='0' y='0'/><point x='300' y='0'/><point x='300' "
           "y='300'/><point x='0' y='300'/></room>\n"
           "<room name='Kitchen'><point x='340' y='0'/><point x='640' y='0'/><point x='640' y='300'/><point "
           "x='340' y='300'/></room>\n</home>\n";
  };
  writeZip(dir / "flat.sh3d", {{"Home.xml", home(true)}, {"0/cube.obj", obj}});
  writeZip(dir / "catalog.jar", {{"README", "empty"}});
  const assets::Scene scene = assets::loadSweetHome(dir / "flat.sh3d", dir / "catalog.jar", nullptr).scene;
  ASSERT_EQ(scene.regions.size(), 2u) << "the bedroom's hidden floor carries the bed";
  sim::GraphBuilderConfig cfg;
  cfg.scan = "flat";
  const sim::NavGraph g = sim::buildNavGraph(scene, cfg);
  std::set<int> rooms;
  for (const auto& n : g.nodes()) rooms.insert(n.room);
  EXPECT_EQ(rooms.size(), 2u);
  EXPECT_EQ(g.componentCount(), 1) << "the door's floor through the 40 cm wall";

  writeZip(dir / "void.sh3d", {{"Home.xml", home(false)}, {"0/cube.obj", obj}});
  const assets::Scene empty = assets::loadSweetHome(dir / "void.sh3d", dir / "catalog.jar", nullptr).scene;
  ASSERT_EQ(empty.regions.size(), 1u) << "a hidden floor with nothing on it is a void";
  EXPECT_EQ(empty.regions[0].name, "Kitchen");
  fs::remove_all(dir);
}

// Pieces tilted by pitch (Sweet Home 3D 5.5 and later): a roof as 3BedroomHouseWithAttic.xml
// builds it, two 3 cm boxes 659 x 548 cm pitched 28 degrees and turned to face each other. The
// ridge is between them (2.6 m above the eaves: the file's heightInPlan 260 cm), the eaves at
// the outer edges, the bottom at the pieces' elevation.
TEST(SweetHome, PitchedPiecesFormTheRoofTheFileDraws) {
  const fs::path dir = testkit::scratchDir("sh3d_pitch");
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const std::string part =
      "name='Roof part' model='0/cube.obj' y='296.6' elevation='9.0' pitch='5.794493' width='659.0' depth='548.0' "
      "height='3.0'";
  writeZip(dir / "roof.sh3d",
           {{"Home.xml", "<?xml version='1.0'?>\n<home version='6000' wallHeight='250'>\n<pieceOfFurniture " + part +
                             " x='663.3' angle='4.712389'/>\n<pieceOfFurniture " + part +
                             " x='180.76' angle='1.5707964'/>\n</home>\n"},
            {"0/cube.obj", obj}});
  writeZip(dir / "catalog.jar", {{"README", "empty"}});
  const assets::SweetHomeImport h = assets::loadSweetHome(dir / "roof.sh3d", dir / "catalog.jar", nullptr);
  EXPECT_EQ(h.footprints_checked, 0u) << "a tilted piece's footprint is not its width x depth";
  const assets::Scene& s = h.scene;
  float lo = 1e9f, hi = -1e9f, x_top = 0, x_min = 1e9f, x_max = -1e9f;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const assets::Vec3& p = s.positions[std::size_t(t[k])];
      lo = std::min(lo, p.z()), x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
      if (p.z() > hi) hi = p.z(), x_top = p.x();
    }
  EXPECT_NEAR(lo, 0.09f, 0.01f);
  EXPECT_NEAR(hi - lo, 2.60f, 0.03f);
  EXPECT_NEAR(x_top, 0.5f * (x_min + x_max), 0.3f) << "the ridge in the middle, not a valley";
  fs::remove_all(dir);
}

// Roll as Sweet Home 3D applies it (rotZ(-roll) after rotX(-pitch), its ModelManager): a
// positive roll lowers the piece's right side (+x), as the attic beams of 3BedroomHouseWithAttic.xml
// (roll 28 degrees, the second turned by 180) rise from the eaves to the ridge between them.
TEST(SweetHome, RolledPiecesTiltAsSweetHome3DTiltsThem) {
  const fs::path dir = testkit::scratchDir("sh3d_roll");
  // A unit box's corners (two specks) and its right face (x = 1), the only large face.
  const std::string obj =
      "v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\nv 1 1 1\nv 0.99 1 1\nv 1 0.99 1\n"
      "v 1 0 0\nv 1 1 0\nv 1 1 1\nv 1 0 1\nf 1 2 3\nf 4 5 6\nf 7 8 9 10\n";
  writeZip(dir / "roll.sh3d", {{"Home.xml",
                                "<?xml version='1.0'?>\n<home version='6000' wallHeight='250'>\n<pieceOfFurniture "
                                "name='Board' model='0/m.obj' x='0' y='0' elevation='0' roll='1.5707964' width='100.0' "
                                "depth='100.0' height='50.0'/>\n</home>\n"},
                               {"0/m.obj", obj}});
  writeZip(dir / "catalog.jar", {{"README", "empty"}});
  const assets::Scene s = assets::loadSweetHome(dir / "roll.sh3d", dir / "catalog.jar", nullptr).scene;
  float lo = 1e9f, hi = -1e9f, face_z = 0, area = 0;
  for (const auto& t : s.triangles) {
    const assets::Vec3 &a = s.positions[std::size_t(t[0])], &b = s.positions[std::size_t(t[1])],
                       &c = s.positions[std::size_t(t[2])];
    for (const auto* p : {&a, &b, &c}) lo = std::min(lo, p->z()), hi = std::max(hi, p->z());
    const float w = 0.5f * (b - a).cross(c - a).norm();
    face_z += w * (a.z() + b.z() + c.z()) / 3.0f, area += w;
  }
  EXPECT_NEAR(hi - lo, 1.0f, 0.02f) << "rolled a quarter turn, the 1 m width stands up";
  EXPECT_NEAR(face_z / area, lo, 0.02f) << "the right face lies at the bottom";
  fs::remove_all(dir);
}

TEST(SweetHome, BadInputIsOneLineAndWritesNothing) {
  const fs::path dir = testkit::scratchDir("sh3d_bad");
  writeFile(dir / "corrupt.sh3d", "PK\x03\x04 this is not really a zip archive");
  writeZip(dir / "old.sh3d", {{"Home", "java serialised"}});
  writeFile(dir / "two_points.xml",
            "<?xml version='1.0'?>\n<home>\n<room name='Kitchen'>\n<point x='0' y='0'/><point x='100' "
            "y='0'/>\n</room>\n</home>\n");
  writeFile(dir / "broken.xml", "<?xml version='1.0'?>\n<home>\n<wall xStart='0'\n</home>\n");
  writeFile(dir / "nan.xml",
            "<?xml version='1.0'?>\n<home>\n<wall xStart='nan' yStart='0' xEnd='1' yEnd='1'/>\n</home>\n");
  const std::map<std::string, std::string> expect = {
      {"corrupt.sh3d", "not a zip archive"},
      {"old.sh3d", "older than 5.3"},
      {"two_points.xml", "two_points.xml:3: <room name='Kitchen'> has 2 point(s); a room polygon needs at least 3"},
      {"broken.xml", "malformed XML"},
      {"nan.xml", "xStart='nan' is not a finite number"}};
  for (const auto& [file, message] : expect) {
    SCOPED_TRACE(file);
    const auto r = testkit::runEmnav(
        "import '" + (dir / file).string() + "' --out '" + (dir / "houses" / "h").string() + "'", dir / "run");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "houses" / "h"));
    EXPECT_FALSE(fs::exists(dir / "houses" / "houses.json"));
  }
}

// A bare Home.xml takes its furniture from Sweet Home 3D's default catalog: without it, import
// says in one line what to install instead of dropping every piece.
TEST(SweetHome, AHomeWithoutItsCatalogSaysWhatToInstall) {
  const fs::path dir = testkit::scratchDir("sh3d_no_catalog");
  const fs::path xml = writeFile(
      dir / "Home.xml",
      "<?xml version='1.0'?>\n<home wallHeight='250'>\n"
      "<wall xStart='0' yStart='0' xEnd='400' yEnd='0' height='250' thickness='10'/>\n"
      "<room name='Kitchen'><point x='0' y='0'/><point x='400' y='0'/><point x='400' y='300'/><point x='0' "
      "y='300'/></room>\n"
      "<pieceOfFurniture catalogId='eTeks#fridge' name='Fridge' model='/com/eteks/sweethome3d/io/resources/fridge.obj' "
      "x='50' y='50' width='60' depth='60' height='180'/>\n</home>\n");
  const auto r = testkit::runEmnav("import '" + xml.string() + "' --out '" + (dir / "houses" / "h").string() + "'",
                                   dir / "run", "EMNAV_SWEETHOME_CATALOG= ");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "emnav: error: " + xml.string() +
                       ": its furniture models are in Sweet Home 3D's default catalog, which is not installed: apt-get "
                       "install sweethome3d (or give --catalog JAR)\n");
  EXPECT_FALSE(fs::exists(dir / "houses" / "h"));
  fs::remove_all(dir);
}

TEST(SweetHome, SvgCutOutShapes) {
  const auto loops = assets::parseSvgPath("M0,0 v1 h1 v-1 z", "test");
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  EXPECT_EQ(loops[0][2], assets::Vec2(1, 1));
  const auto two = assets::parseSvgPath("M 0 0 L 0.5 0 L 0.5 1 Z m 0.6 0 l 0.4 0 l 0 1 z", "test");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1][0], assets::Vec2(0.6f, 0));
  EXPECT_EQ(two[1][2], assets::Vec2(1.0f, 1));
  EXPECT_NE(test::errorOf([] { assets::parseSvgPath("M0,0 X1", "f.xml:3"); }).find("unknown SVG command"),
            std::string::npos);
}
