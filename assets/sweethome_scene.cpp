#include "assets/sweethome_scene.h"

#include "assets/core/error.h"
#include "assets/furniture_categories.h"
#include "assets/importer.h"
#include "assets/name_match.h"
#include "assets/named_regions.h"
#include "assets/polygon_tess.h"
#include "assets/scene_builder.h"
#include "assets/sweethome_home.h"
#include "assets/sweethome_walls.h"
#include "assets/zip_archive.h"
#include "assets/zip_models.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace emnav::assets {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Sweet Home 3D's plan -> emnav: (x, y up, z = plan y) in cm -> (x, -z, y) in metres.
Eigen::Affine3f toEmnav() {
  Eigen::Matrix3f m;
  m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  Eigen::Affine3f a = Eigen::Affine3f::Identity();
  a.linear() = m * 0.01f;
  return a;
}

// Where a piece stands: its model frame (y up, cm, bottom centre at the origin) moved to the
// piece's place: turned by -angle about y (the plan's angle is clockwise on screen), at x,
// the level's elevation + its own, y.
// The piece's frame (Sweet Home 3D's axes, cm; the model fitted with its base at y = 0): turned
// by its angle and tilted by pitch and roll about its centre as Sweet Home 3D does, its
// elevation then the bottom of the tilted box (a roof part is a thin box pitched to the slope).
Eigen::Affine3f placement(const SweetHomePiece& p, float base_cm) {
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(-p.angle, Vec3::UnitY()).toRotationMatrix();
  if (p.pitch == 0 && p.roll == 0)
    return toEmnav() * Eigen::Translation3f(p.x, base_cm + p.elevation, p.y) * Eigen::Affine3f(turn);
  // As Sweet Home 3D 7.0's ModelManager.getPieceOfFurnitureNormalizedModelTransformation (read in
  // the Debian jar's bytecode): rotZ(-roll) * rotX(-pitch), pitch first, then roll.
  const Eigen::Matrix3f tilt = turn * Eigen::AngleAxisf(-p.roll, Vec3::UnitZ()).toRotationMatrix() *
                               Eigen::AngleAxisf(-p.pitch, Vec3::UnitX()).toRotationMatrix();
  float half = 0;  // half the tilted box's height
  for (float sx : {-1.0f, 1.0f})
    for (float sy : {-1.0f, 1.0f})
      for (float sz : {-1.0f, 1.0f})
        half = std::max(half, (tilt * Vec3(sx * p.width, sy * p.height, sz * p.depth) / 2).y());
  return toEmnav() * Eigen::Translation3f(p.x, base_cm + p.elevation + half, p.y) * Eigen::Affine3f(tilt) *
         Eigen::Translation3f(0, -p.height / 2, 0);
}

// A name or catalog id mentions `needle` (lower case), ignoring case as name_match.h does
// (German capitals too: "TÜR").
bool contains(const std::string& haystack, const char* needle) {
  return foldName(haystack).find(needle) != std::string::npos;
}

// A staircase: it cuts the floor above, or its name says so in one of the catalog's languages.
bool isStair(const SweetHomePiece& p) {
  if (!p.staircase_cutout.empty() || contains(p.catalog_id, "stair")) return true;
  const std::string name = " " + foldName(p.name) + " ";
  for (const char* stem : {"stair", "treppe", "escalier", "escalera", "лестниц", "楼梯"})  // Wendeltreppe, Staircase
    if (name.find(stem) != std::string::npos) return true;
  for (const char* word : {" scala ", " trap "})  // not "Trapezoid table"
    if (name.find(word) != std::string::npos) return true;
  return false;
}

// A door, or a French window down to the floor: people walk through it.
bool isPassable(const SweetHomePiece& p) {
  if (!p.door_or_window) return false;
  if (contains(p.name, "door") || contains(p.catalog_id, "door") || contains(p.name, "tür")) return true;
  return p.elevation <= 30.0f && p.height >= 190.0f;
}

std::string categoryOf(const SweetHomePiece& p) {
  if (isStair(p)) return "stairs";
  if (p.door_or_window) return contains(p.name, "window") || contains(p.catalog_id, "window") ? "window" : "door";
  // Roofs and doors modelled as furniture ("Roof part", "Garage roof", "Garage door") are the
  // building, not its contents.
  if (contains(p.name, "roof") || contains(p.name, "dach")) return "roof";
  for (const char* door : {"door", "tür", "garagentor", "porte", "puerta", "deur"})
    if (contains(p.name, door)) return "door";
  std::string c = furnitureCategoryFromName(p.name);
  if (c.empty()) {  // "eTeks#bed140x190" -> "bed"
    std::string id = p.catalog_id.substr(p.catalog_id.find('#') == std::string::npos ? 0 : p.catalog_id.find('#') + 1);
    std::string words;
    for (char ch : id) {
      if (std::isdigit(static_cast<unsigned char>(ch))) break;
      if (std::isupper(static_cast<unsigned char>(ch)) && !words.empty()) words += ' ';
      words += char(std::tolower(static_cast<unsigned char>(ch)));
    }
    c = furnitureCategoryFromName(words);
  }
  return c.empty() ? "furniture" : c;
}

// The staircase's cut-out outlines in emnav's frame.
std::vector<Contour> cutOutOf(const SweetHomePiece& p, const std::string& where) {
  std::vector<Contour> out;
  const float cs = std::cos(-p.angle), sn = std::sin(-p.angle);
  const Vec2 c = fromPlan(Vec2(p.x, p.y));
  for (const auto& loop : parseSvgPath(p.staircase_cutout, where)) {
    Contour k;
    for (const Vec2& u : loop) {
      float dx = (u.x() - 0.5f) * p.width * 0.01f, dy = -(u.y() - 0.5f) * p.depth * 0.01f;
      if (p.mirrored) dx = -dx;
      k.emplace_back(c.x() + cs * dx - sn * dy, c.y() + sn * dx + cs * dy);
    }
    if (k.size() >= 3) out.push_back(std::move(k));
  }
  return out;
}

struct StairCut {
  std::vector<Contour> outline;
  float z0, z1;  // metres
};

std::vector<Contour> cutsAt(const std::vector<StairCut>& stairs, float z) {
  std::vector<Contour> out;
  for (const auto& s : stairs)
    if (z > s.z0 + 0.1f && z <= s.z1 + 0.01f) out.insert(out.end(), s.outline.begin(), s.outline.end());
  return out;
}

// How far (metres) object `obj`'s triangles stand out from or fall short of the piece's box
// in Home.xml, measured along the piece's width and depth axes (from the plan's x, y and angle,
// sweethome_walls.h pieceFootprint) and in height.
float footprintError(const SweetHomePiece& p, float base_cm, const SceneBuilder& b, int obj) {
  const std::array<Vec2, 4> fp = pieceFootprint(p);
  const Vec2 c = (fp[0] + fp[2]) / 2, ex = (fp[1] - fp[0]).normalized(), ey = (fp[3] - fp[0]).normalized();
  Eigen::Vector3f lo = Vec3::Constant(1e9f), hi = Vec3::Constant(-1e9f);
  const Scene& s = b.peek();
  for (std::size_t t = s.triangles.size(); t-- > 0 && s.triangle_object[t] == obj;)
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = s.positions[std::size_t(s.triangles[t][k])];
      const Vec3 q((Vec2(v.x(), v.y()) - c).dot(ex), (Vec2(v.x(), v.y()) - c).dot(ey), v.z());
      lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    }
  const float w = p.width * 0.005f, d = p.depth * 0.005f, z0 = (base_cm + p.elevation) * 0.01f;
  const float z1 = z0 + p.height * 0.01f;
  return std::max({std::abs(lo.x() + w), std::abs(hi.x() - w), std::abs(lo.y() + d), std::abs(hi.y() - d),
                   std::abs(lo.z() - z0), std::abs(hi.z() - z1)});
}

// A room drawn without its floor (floorVisible false) still has one where furniture stands on
// it (a bed does not float) and no shown room's floor covers it already: users hide a floor to
// see the plan, not to make a hole. A void over the storey below (a mezzanine's opening) has
// no furniture standing in it.
bool hiddenFloorCarriesFurniture(const SweetHome& home, const SweetHomeRoom& room) {
  Region outline;
  for (const Vec2& p : room.points) outline.polygon.push_back(p);
  Vec2 c(0, 0);
  for (const Vec2& p : room.points) c += p / float(room.points.size());
  const int level = home.levelIndex(room.level);
  for (const auto& other : home.rooms) {
    if (&other == &room || !other.floor_visible || home.levelIndex(other.level) != level) continue;
    Region shown;
    for (const Vec2& p : other.points) shown.polygon.push_back(p);
    if (shown.contains(c)) return false;
  }
  for (const auto& p : home.pieces)
    if (p.visible && !p.door_or_window && home.levelIndex(p.level) == level && p.elevation < 5.0f &&
        outline.contains(Vec2(p.x, p.y)))
      return true;
  return false;
}

}  // namespace

fs::path defaultSweetHomeCatalog() {
  // EMNAV_SWEETHOME_CATALOG overrides where the catalog is ("" for none: tests of its absence).
  if (const char* env = std::getenv("EMNAV_SWEETHOME_CATALOG")) return env;
  const fs::path jar = "/usr/share/sweethome3d/sweethome3d.jar";
  std::error_code ec;
  return fs::is_regular_file(jar, ec) ? jar : fs::path();
}

bool isSweetHomeFile(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".sh3d") return true;
  if (ext != ".xml") return false;
  std::ifstream in(path);
  std::string head(512, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head.find("<home") != std::string::npos;
}

namespace {

// A .sh3d (a zip with Home.xml and the home's own models) or a bare Home.xml.
struct HomeFile {
  std::unique_ptr<ZipArchive> archive;  // null for a bare Home.xml
  std::string xml, xml_name;
};

HomeFile readHomeFile(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(file, "no such file");
  HomeFile h;
  h.xml_name = file;
  if (lower(path.extension().string()) == ".sh3d") {
    h.archive = std::make_unique<ZipArchive>(path);
    if (!h.archive->has("Home.xml"))
      throw Error(file, h.archive->has("Home") ? "no Home.xml entry (saved by Sweet Home 3D older than 5.3: open and "
                                                 "save it again in a newer one)"
                                               : "not a Sweet Home 3D file (no Home.xml entry)");
    h.xml = h.archive->read("Home.xml");
    h.xml_name = file + ":Home.xml";
  } else {
    std::ifstream in(path, std::ios::binary);
    h.xml.assign(std::istreambuf_iterator<char>(in), {});
  }
  return h;
}

// A home's furniture is in its .sh3d or, for a bare Home.xml, in Sweet Home 3D's default
// catalog: without the catalog the home would lose its furniture, one warning a piece.
void requireModels(const SweetHome& home, const ZipArchive* archive, const ZipArchive* catalog,
                   const std::string& file) {
  if (catalog) return;
  for (const auto& p : home.pieces) {
    std::string entry = p.model;
    while (!entry.empty() && entry.front() == '/') entry.erase(0, 1);
    if (p.visible && !entry.empty() && !(archive && archive->has(entry)))
      throw Error(file,
                  "its furniture models are in Sweet Home 3D's default catalog, which is not installed: "
                  "apt-get install sweethome3d (or give --catalog JAR)");
  }
}

}  // namespace

SweetHomeImport loadSweetHome(const fs::path& path, const fs::path& catalog_path, std::vector<std::string>* warnings) {
  const std::string file = path.string();
  const HomeFile hf = readHomeFile(path);
  const std::string& xml_name = hf.xml_name;
  const ZipArchive* archive = hf.archive.get();
  const SweetHome home = parseSweetHomeXml(hf.xml, xml_name);
  if (home.walls.empty() && home.rooms.empty() && home.pieces.empty())
    throw Error(file, "the home is empty (no walls, rooms or furniture)");

  const fs::path cat = catalog_path.empty() ? defaultSweetHomeCatalog() : catalog_path;
  std::unique_ptr<ZipArchive> catalog;
  if (!cat.empty()) catalog = std::make_unique<ZipArchive>(cat);
  requireModels(home, archive, catalog.get(), file);
  ZipModels models({archive, catalog.get()});

  SweetHomeImport out;
  out.rooms_in_file = home.rooms.size();
  for (const auto& l : home.levels) out.levels.push_back({l.name, l.elevation * 0.01f, l.height * 0.01f, l.visible});
  if (out.levels.empty()) out.levels.push_back({"", 0.0f, home.wall_height * 0.01f, true});

  SceneBuilder b;
  const int wall_mat = b.addMaterial("wall", Vec3(0.85f, 0.84f, 0.8f));
  const int default_floor = b.addMaterial("floor", Vec3(0.55f, 0.42f, 0.3f));  // rooms of no floorColor
  const int default_ceiling = b.addMaterial("ceiling", Vec3(0.95f, 0.95f, 0.95f));
  const int frame_mat = b.addMaterial("door frame", Vec3(0.9f, 0.9f, 0.88f));
  auto warn = [&](const std::string& w) {
    if (warnings) warnings->push_back(w);
  };

  std::vector<StairCut> stairs;
  std::vector<WallOpening> openings_all;
  std::vector<std::string> opening_level;
  for (const auto& p : home.pieces) {
    if (!p.visible) continue;
    const float base = (home.levelElevation(p.level) + p.elevation) * 0.01f;
    if (!p.staircase_cutout.empty())
      stairs.push_back({cutOutOf(p, xml_name + ":" + std::to_string(p.line)), base, base + p.height * 0.01f});
    if (p.door_or_window) {
      openings_all.push_back({pieceFootprint(p), base, base + p.height * 0.01f});
      opening_level.push_back(p.level.empty() && !home.levels.empty() ? home.levels[0].id : p.level);
    }
  }

  // Walls.
  for (std::size_t i = 0; i < home.walls.size(); ++i) {
    const SweetHomeWall& w = home.walls[i];
    const std::string level = w.level.empty() && !home.levels.empty() ? home.levels[0].id : w.level;
    std::vector<WallOpening> openings;
    for (std::size_t k = 0; k < openings_all.size(); ++k)
      if (opening_level[k] == level) openings.push_back(openings_all[k]);
    const float h0 = w.height > 0 ? w.height : home.wall_height;
    const float h1 = w.height_at_end > 0 ? w.height_at_end : h0;
    const int obj = b.addObject("wall_" + std::to_string(i), "wall");
    addSweetHomeWall(b, w, home.levelElevation(w.level) * 0.01f, h0, h1, openings, wall_mat, obj);
  }

  // Rooms: floors and ceilings, minus the staircases' openings; their outlines become regions.
  std::vector<RoomOutline> outlines;
  for (std::size_t i = 0; i < home.rooms.size(); ++i) {
    const SweetHomeRoom& r = home.rooms[i];
    Contour poly;
    for (const Vec2& p : r.points) poly.push_back(fromPlan(p));
    if (signedArea(poly) < 0) std::reverse(poly.begin(), poly.end());
    const float z = home.levelElevation(r.level) * 0.01f, top = z + home.levelHeight(r.level) * 0.01f;
    const std::string name = r.name.empty() ? "room_" + std::to_string(i) : r.name;
    const bool has_floor = r.floor_visible || hiddenFloorCarriesFurniture(home, r);
    if (has_floor) {
      const int obj = b.addObject("floor_" + name, "floor");
      const int floor_mat = r.has_floor_color ? b.addMaterial("floor " + name, r.floor_color) : default_floor;
      for (const auto& t : tessellateDifference({poly}, cutsAt(stairs, z)))
        b.triangle(Vec3(t[0].x(), t[0].y(), z), Vec3(t[1].x(), t[1].y(), z), Vec3(t[2].x(), t[2].y(), z), floor_mat,
                   obj);
    }
    if (r.ceiling_visible) {
      const int obj = b.addObject("ceiling_" + name, "ceiling");
      const int ceiling_mat = r.has_ceiling_color ? b.addMaterial("ceiling " + name, r.ceiling_color) : default_ceiling;
      for (const auto& t : tessellateDifference({poly}, cutsAt(stairs, top)))
        b.triangle(Vec3(t[0].x(), t[0].y(), top), Vec3(t[2].x(), t[2].y(), top), Vec3(t[1].x(), t[1].y(), top),
                   ceiling_mat, obj);
    }
    if (has_floor)
      outlines.push_back({r.name, poly, z, top - z, false, ""});
    else
      ++out.rooms_floorless;
  }

  // Pieces.
  for (const auto& p : home.pieces) {
    if (!p.visible) continue;
    ++out.pieces_in_file;
    const float base_cm = home.levelElevation(p.level);
    const std::string label = p.name.empty() ? p.catalog_id : p.name;
    const int obj = b.addObject(label, categoryOf(p));
    const Eigen::Affine3f place = placement(p, base_cm);
    if (isPassable(p)) {  // the frame: two 4 cm jambs across the opening's depth
      SceneBuilder frame;
      frame.addObject("frame", "door");
      const float j = std::min(4.0f, p.width / 4), d = std::min(p.depth, 30.0f) / 2;
      frame.box(Vec3(-p.width / 2, 0, -d), Vec3(-p.width / 2 + j, p.height, d), 0, 1);
      frame.box(Vec3(p.width / 2 - j, 0, -d), Vec3(p.width / 2, p.height, d), 0, 1);
      b.appendInstance(frame.build(), place, obj, frame_mat);
      // The floor through the wall: rooms' floors end at the wall's faces, and a thick wall
      // would leave a gap under its door that nothing could cross.
      if (p.elevation < 5.0f) {
        SceneBuilder sill;
        sill.addObject("threshold", "floor");
        const float sd = std::min(p.depth, 50.0f) / 2;
        sill.box(Vec3(-p.width / 2, -1.0f, -sd), Vec3(p.width / 2, 0, sd), 0, 1);
        b.appendInstance(sill.build(), place, b.addObject(label + " threshold", "floor"), default_floor);
      }
      continue;
    }
    std::string why;
    const auto model = models.get(p.model, why);
    int mat = -1;
    if (p.has_color) mat = b.addMaterial(label, p.color);
    if (model) {
      b.appendInstance(*model,
                       place * fitModelToBox(*model, p.model_rotation, Vec3(p.width, p.height, p.depth), p.mirrored),
                       obj, mat);
      if (p.pitch == 0 && p.roll == 0) {  // a tilted piece's footprint is not its width x depth
        const float off = footprintError(p, base_cm, b, obj);
        ++out.footprints_checked;
        if (off > 0.02f) ++out.footprints_off;
        out.footprint_worst = std::max(out.footprint_worst, off);
      }
    } else {
      ++out.models_missing;
      warn(xml_name + ":" + std::to_string(p.line) + ": '" + label + "': " + why + "; built as its " +
           std::to_string(int(p.width)) + "x" + std::to_string(int(p.depth)) + "x" + std::to_string(int(p.height)) +
           " cm box");
      SceneBuilder box;
      box.addObject("box", "furniture");
      box.box(Vec3(-p.width / 2, 0, -p.depth / 2), Vec3(p.width / 2, p.height, p.depth / 2), 0, 1);
      b.appendInstance(box.build(), place, obj, mat >= 0 ? mat : b.addMaterial(label, Vec3(0.6f, 0.6f, 0.6f)));
    }
  }

  out.scene = b.build();
  out.scene.source = file;
  addRoomRegions(out.scene, outlines, warnings);
  assignRegions(out.scene);
  if (out.scene.triangles.empty())
    throw Error(file, "the home has no geometry (no walls, floors or furniture to build)");
  return out;
}

}  // namespace emnav::assets
