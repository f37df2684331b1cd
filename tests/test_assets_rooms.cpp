// Rooms a mesh names itself: the room-type table (English and German names), IFC's string
// escapes, and regions from room_<Name> floors and IFC spaces, on a mesh written here and on
// the FZK-Haus (Debian's assimp-testmodels).
#include "assets/ifc_text.h"
#include "assets/importer.h"
#include "assets/named_regions.h"
#include "assets/room_types.h"
#include "assets/step_file.h"
#include "tests/support/asset_fixtures.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace emnav;
using namespace emnav::assets;
namespace fs = std::filesystem;

TEST(RoomTypes, NamesInEnglishAndGermanGiveTheirType) {
  const std::pair<const char*, const char*> cases[] = {{"Küche", "kitchen"},
                                                       {"KÜCHE", "kitchen"},
                                                       {"Bad", "bathroom"},
                                                       {"Schlafzimmer", "bedroom"},
                                                       {"Wohnen", "living room"},
                                                       {"Flur", "hallway"},
                                                       {"Buero", "office"},
                                                       {"Galerie", "landing"},
                                                       {"Master Bedroom 2", "bedroom"},
                                                       {"Living Room", "living room"},
                                                       {"WC-1", "toilet"},
                                                       {"Kinderschlafzimmer", "bedroom"},
                                                       {"Wohnküche", "kitchen"},
                                                       {"Garage", "garage"},
                                                       {"Terrasse", "terrace"},
                                                       {"Balkon", "balcony"},
                                                       {"Eingang", "entryway"},
                                                       {"Abstellraum", "storage"},
                                                       {"dining_room", "dining room"},
                                                       {"Atelier", ""},
                                                       {"", ""}};
  for (const auto& [name, label] : cases) EXPECT_EQ(roomLabelFromName(name), label) << name;
}

// Names as homes in other languages write them, none taken from the development homes:
// Italian, French, Spanish, Dutch, Russian and Chinese, with their accents and capitals, and
// German compounds of a known name and "Raum".
TEST(RoomTypes, NamesInOtherLanguagesAndCompoundsAreTyped) {
  const std::vector<std::pair<std::string, std::string>> cases = {{"Salone", "living room"},
                                                                  {"Cucina abitabile", "kitchen"},
                                                                  {"Bagno padronale", "bathroom"},
                                                                  {"Camera da letto 2", "bedroom"},
                                                                  {"Cameretta", "bedroom"},
                                                                  {"Ripostiglio", "storage"},
                                                                  {"Sala da pranzo", "dining room"},
                                                                  {"Corridoio", "hallway"},
                                                                  {"Ingresso", "entryway"},
                                                                  {"Lavanderia", "laundry room"},
                                                                  {"Séjour", "living room"},
                                                                  {"SÉJOUR", "living room"},
                                                                  {"Cuisine américaine", "kitchen"},
                                                                  {"Chambre 1", "bedroom"},
                                                                  {"Salle de bains", "bathroom"},
                                                                  {"Salle d'eau", "bathroom"},
                                                                  {"Salle à manger", "dining room"},
                                                                  {"Couloir", "hallway"},
                                                                  {"Entrée", "entryway"},
                                                                  {"Buanderie", "laundry room"},
                                                                  {"Cellier", "storage"},
                                                                  {"Bureau", "office"},
                                                                  {"Dormitorio principal", "bedroom"},
                                                                  {"Baño", "bathroom"},
                                                                  {"Cocina", "kitchen"},
                                                                  {"Pasillo", "hallway"},
                                                                  {"Despacho", "office"},
                                                                  {"Trastero", "storage"},
                                                                  {"Terraza", "terrace"},
                                                                  {"Woonkamer", "living room"},
                                                                  {"Slaapkamer 2", "bedroom"},
                                                                  {"Badkamer", "bathroom"},
                                                                  {"Keuken", "kitchen"},
                                                                  {"Berging", "storage"},
                                                                  {"Zolder", "storage"},
                                                                  {"Studeerkamer", "office"},
                                                                  {"Гостиная", "living room"},
                                                                  {"Кухня", "kitchen"},
                                                                  {"КУХНЯ", "kitchen"},
                                                                  {"Спальня 1", "bedroom"},
                                                                  {"Ванная", "bathroom"},
                                                                  {"Коридор", "hallway"},
                                                                  {"Прихожая", "entryway"},
                                                                  {"客厅", "living room"},
                                                                  {"厨房", "kitchen"},
                                                                  {"主卧室", "bedroom"},
                                                                  {"次卧", "bedroom"},
                                                                  {"卫生间", "toilet"},
                                                                  {"书房", "office"},
                                                                  {"阳台", "balcony"},
                                                                  {"Heizungsraum", "storage"},
                                                                  {"Technikraum", "storage"},
                                                                  {"Kellerraum 3", "storage"},
                                                                  {"Fahrradraum", ""}};
  for (const auto& [name, label] : cases) EXPECT_EQ(roomLabelFromName(name), label) << name;
}

TEST(RoomTypes, OutdoorRoomsAreMarkedAndTheGeneratorsTypesComeFirst) {
  for (const char* l : {"terrace", "balcony", "garden", "roof", "outdoor"}) {
    ASSERT_NE(roomTypeOfLabel(l), nullptr) << l;
    EXPECT_TRUE(roomTypeOfLabel(l)->outdoor) << l;
  }
  for (const char* l : {"kitchen", "garage", "landing", "stairs"}) EXPECT_FALSE(roomTypeOfLabel(l)->outdoor) << l;
  EXPECT_EQ(roomTypeOfLabel("ballroom"), nullptr);
  const std::vector<std::string> first = {"living room", "kitchen", "dining room",  "bedroom", "bathroom", "toilet",
                                          "office",      "hallway", "laundry room", "closet",  "entryway", "stairs"};
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(roomTypes()[i].label, first[i]);
}

TEST(IfcText, StepStringEscapesDecodeToUtf8) {
  EXPECT_EQ(decodeStepString("K\\S\\|che"), "Küche");
  EXPECT_EQ(decodeStepString("Stra\\X\\DFe"), "Straße");
  EXPECT_EQ(decodeStepString("\\X2\\00FC00E4\\X0\\"), "üä");
  EXPECT_EQ(decodeStepString("\\X2\\D83DDE00\\X0\\"), "\xF0\x9F\x98\x80");  // a surrogate pair
  EXPECT_EQ(decodeStepString("It''s a \\\\ path"), "It's a \\ path");
  EXPECT_EQ(decodeStepString("broken \\X2\\00F"), "broken \\X2\\00F");  // kept as written
}

// Exporters write STEP instances with spaces (Allplan's IFC2x: "IFCSPACE ("), line breaks inside
// an instance and comments; the grammar allows them all, and the reader takes them all.
TEST(IfcText, StepInstancesAreReadHoweverTheyAreSpaced) {
  const std::string text =
      "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC2X_FINAL'));\nENDSEC;\nDATA;\n"
      "#1=IFCSPACE('0aaaaaaaaaaaaaaaaaaaaa',#2,'1',$,$,#3,#4,'K\\S\\|che',.ELEMENT.,.INTERNAL.,$);\n"
      "#10 = IFCSPACE ('0bbbbbbbbbbbbbbbbbbbbb', #2, 'Flur-1-H-1', $, $, #3, #4,\n  'Flur', .ELEMENT., .INTERNAL.);\n"
      "/* a comment with #11=IFCSPACE('x'); inside */\n"
      "#12= IFCSPACE(\n'0ccccccccccccccccccccc',#2,'T',$,$,#3,#4,$,.ELEMENT.,.EXTERNAL.);\n"
      "#13=IFCRELAGGREGATES('r',#2,$,$,#1,(#10,#12));\nENDSEC;\nEND-ISO-10303-21;\n";
  const StepFile f = parseStep(text);
  EXPECT_EQ(f.schema, "IFC2X_FINAL");
  ASSERT_EQ(f.ofType("IFCSPACE").size(), 3u);
  EXPECT_EQ(stepString(f.entities.at(1).args[7]), "Küche");
  EXPECT_EQ(stepString(f.entities.at(10).args[2]), "Flur-1-H-1");
  EXPECT_EQ(stepString(f.entities.at(10).args[7]), "Flur");
  EXPECT_EQ(f.entities.at(12).args[9], ".EXTERNAL.");
  EXPECT_EQ(f.entities.count(11), 0u);  // inside the comment
  EXPECT_EQ(stepList(f.entities.at(13).args[5]), (std::vector<std::string>{"#10", "#12"}));
  EXPECT_EQ(stepReference("#10"), 10);
  EXPECT_EQ(stepReference("$"), -1);
  EXPECT_DOUBLE_EQ(stepNumber("2.75", 0), 2.75);
  EXPECT_DOUBLE_EQ(stepNumber("$", -1), -1);
  EXPECT_TRUE(parseStep("not a step file").entities.empty());
}

// Exporters group a flat's spaces in an IfcZone (IfcRelAssignsToGroup): each space gets its
// zone's name, or "zone #id" when it has none; a space in no zone, none; the first zone wins.
TEST(IfcText, SpacesGetTheZoneTheFileAssignsThemTo) {
  const fs::path dir = testkit::scratchDir("ifc_zones");
  testkit::writeText(dir / "flats.ifc",
                     "ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC2X3'));\nENDSEC;\nDATA;\n"
                     "#1=IFCSPACE('0aaaaaaaaaaaaaaaaaaaaa',#9,'1',$,$,$,$,'Kitchen',.ELEMENT.,.INTERNAL.,$);\n"
                     "#2=IFCSPACE('0bbbbbbbbbbbbbbbbbbbbb',#9,'2',$,$,$,$,'Bath',.ELEMENT.,.INTERNAL.,$);\n"
                     "#3=IFCSPACE('0ccccccccccccccccccccc',#9,'3',$,$,$,$,'Stairwell',.ELEMENT.,.INTERNAL.,$);\n"
                     "#4=IFCSPACE('0ddddddddddddddddddddd',#9,'4',$,$,$,$,'Living',.ELEMENT.,.INTERNAL.,$);\n"
                     "#20=IFCZONE('z1',#9,'Flat 1',$,$);\n#21=IFCZONE('z2',#9,$,$,$);\n"
                     "#30=IFCRELASSIGNSTOGROUP('g1',#9,$,$,(#1,#2),$,#20);\n"
                     "#31=IFCRELASSIGNSTOGROUP('g2',#9,$,$,(#4,#2),$,#21);\n"
                     "#32=IFCRELASSIGNSTOGROUP('g3',#9,$,$,(#3),$,#1);\nENDSEC;\nEND-ISO-10303-21;\n");
  const auto spaces = readIfcSpaces(dir / "flats.ifc");
  ASSERT_EQ(spaces.size(), 4u);
  EXPECT_EQ(spaces.at("0aaaaaaaaaaaaaaaaaaaaa").zone, "Flat 1");
  EXPECT_EQ(spaces.at("0bbbbbbbbbbbbbbbbbbbbb").zone, "Flat 1") << "the first zone wins";
  EXPECT_EQ(spaces.at("0ddddddddddddddddddddd").zone, "zone #21");
  EXPECT_EQ(spaces.at("0ccccccccccccccccccccc").zone, "") << "a group that is no IfcZone";
}

TEST(NamedRegions, RoomFloorNodesBecomeLabelledRegions) {
  const fs::path dir = testkit::scratchDir("named_regions");
  testkit::writeText(dir / "rooms.obj", testkit::kRoomNodesObj);
  std::vector<std::string> warnings;
  ImportOptions io;
  io.log_warnings = false;
  const Scene s = loadScene(dir / "rooms.obj", io, &warnings);
  ASSERT_EQ(s.regions.size(), 3u);
  std::map<std::string, const Region*> by_name;
  for (const auto& r : s.regions) by_name[r.name] = &r;
  ASSERT_TRUE(by_name.count("Kitchen") && by_name.count("Schlafzimmer") && by_name.count("Galerie"));
  EXPECT_EQ(by_name["Kitchen"]->label, "kitchen");
  EXPECT_NEAR(by_name["Kitchen"]->area(), 12.0f, 1e-4f);
  EXPECT_EQ(by_name["Kitchen"]->polygon.size(), 4u);
  EXPECT_EQ(by_name["Schlafzimmer"]->label, "bedroom");
  EXPECT_NEAR(by_name["Schlafzimmer"]->area(), 12.0f, 1e-4f);
  EXPECT_EQ(by_name["Schlafzimmer"]->polygon.size(), 6u);  // the L's corners, no collinear points
  EXPECT_EQ(by_name["Kitchen"]->level, 0);
  EXPECT_EQ(by_name["Galerie"]->level, 1);
  EXPECT_NEAR(by_name["Galerie"]->floor_z, 3.0f, 1e-5f);
  // In emnav's frame (z up, OBJ's -z is +y) the kitchen spans y in [0, 3]: a point inside it
  // lies in the region, and its floor triangles belong to it.
  EXPECT_EQ(s.regionAt(Vec3(2, 1.5f, 1.0f)), by_name["Kitchen"]->id);
  EXPECT_EQ(s.regionAt(Vec3(8, 3.0f, 1.0f)), -1);  // the L's missing corner
  EXPECT_EQ(s.regionAt(Vec3(6, 3.0f, 1.0f)), by_name["Schlafzimmer"]->id);
  EXPECT_EQ(s.triangle_region[0], by_name["Kitchen"]->id);
  fs::remove_all(dir);
}

TEST(NamedRegions, OutlineOfADegenerateFloorIsNoRegion) {
  Scene s;
  s.source = "x.obj";
  RegionShape sliver;
  sliver.name = "Bad";
  sliver.triangles.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0.001f, 0)});
  std::vector<std::string> warnings;
  addNamedRegions(s, {sliver}, &warnings);
  EXPECT_TRUE(s.regions.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("room 'Bad'"), std::string::npos) << warnings[0];
}

TEST(NamedRegions, FzkHausSpacesAreItsSevenRoomsOnTwoFloors) {
  const fs::path fzk = "/usr/share/assimp/models/IFC/AC14-FZK-Haus.ifc";
  if (!fs::exists(fzk)) GTEST_SKIP() << "no " << fzk << " (Debian's assimp-testmodels)";
  const auto spaces = readIfcSpaces(fzk);
  ASSERT_EQ(spaces.size(), 7u);
  EXPECT_EQ(spaces.at("3XKNTrXCz5g9BsmhXXKfBm").long_name, "Küche");
  ImportOptions io;
  io.log_warnings = false;
  const Scene s = loadScene(fzk, io);
  std::multiset<std::string> labels;
  std::set<int> levels;
  for (const auto& r : s.regions) {
    labels.insert(r.label);
    levels.insert(r.level);
    EXPECT_GT(r.area(), 2.0f) << r.name;
    EXPECT_GT(r.height, 2.0f) << r.name;  // from the space's volume
  }
  EXPECT_EQ(labels, (std::multiset<std::string>{"bathroom", "bedroom", "hallway", "kitchen", "landing", "living room",
                                                "office"}));
  EXPECT_EQ(levels, (std::set<int>{0, 1}));
  // The spaces' volumes are not rendered geometry: no object is a space.
  for (const auto& o : s.objects) EXPECT_EQ(o.name.rfind("IfcSpace", 0), std::string::npos) << o.name;
}
