#include "assets/sweethome_home.h"

#include "assets/core/error.h"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace emnav::assets {
namespace {

using tinyxml2::XMLElement;

class Reader {
 public:
  Reader(SweetHome& home) : home_(home) {}

  std::string at(const XMLElement& e) const { return home_.file + ":" + std::to_string(e.GetLineNum()); }

  float number(const XMLElement& e, const char* name, float fallback, bool required = false) const {
    const char* v = e.Attribute(name);
    if (!v) {
      if (required) throw Error(at(e), std::string("<") + e.Name() + "> has no " + name);
      return fallback;
    }
    char* end = nullptr;
    const float f = std::strtof(v, &end);
    if (end == v || *end != '\0' || !std::isfinite(f))
      throw Error(at(e), std::string("<") + e.Name() + "> " + name + "='" + v + "' is not a finite number");
    return f;
  }
  // A whole number attribute (an index) within +-1e6: a float such as 6.7e31 does not fit an
  // int (undefined behaviour, found by fuzzing).
  int integer(const XMLElement& e, const char* name, int fallback) const {
    const float f = number(e, name, float(fallback));
    if (std::abs(f) > 1e6f)
      throw Error(at(e), std::string("<") + e.Name() + "> " + name + "=" + std::to_string(f) + " is out of range");
    return int(f);
  }
  static std::string text(const XMLElement& e, const char* name) {
    const char* v = e.Attribute(name);
    return v ? v : "";
  }
  static bool flag(const XMLElement& e, const char* name, bool fallback) {
    const char* v = e.Attribute(name);
    return v ? std::strcmp(v, "true") == 0 : fallback;
  }

  // An AARRGGBB (sRGB) attribute as a linear colour; false when absent.
  bool color(const XMLElement& e, const char* name, Vec3& out) const {
    const char* c = e.Attribute(name);
    if (!c) return false;
    char* end = nullptr;
    const unsigned long argb = std::strtoul(c, &end, 16);
    if (end == c || *end != '\0')
      throw Error(at(e), std::string("<") + e.Name() + "> " + name + "='" + c + "' is not an AARRGGBB colour");
    auto lin = [](unsigned long v) { return std::pow(float(v & 0xff) / 255.0f, 2.2f); };
    out = Vec3(lin(argb >> 16), lin(argb >> 8), lin(argb));
    return true;
  }

  void level(const XMLElement& e) {
    SweetHomeLevel l;
    l.id = text(e, "id");
    l.name = text(e, "name");
    l.elevation = number(e, "elevation", 0, true);
    l.floor_thickness = number(e, "floorThickness", 12);
    l.height = number(e, "height", home_.wall_height);
    l.elevation_index = integer(e, "elevationIndex", 0);
    l.visible = flag(e, "visible", true) && flag(e, "viewable", true);
    home_.levels.push_back(l);
  }

  void wall(const XMLElement& e) {
    SweetHomeWall w;
    w.level = text(e, "level");
    w.start = Vec2(number(e, "xStart", 0, true), number(e, "yStart", 0, true));
    w.end = Vec2(number(e, "xEnd", 0, true), number(e, "yEnd", 0, true));
    w.thickness = number(e, "thickness", 10);
    w.height = number(e, "height", -1);
    w.height_at_end = number(e, "heightAtEnd", -1);
    w.arc_extent = number(e, "arcExtent", 0);
    if (std::abs(w.arc_extent) > float(2 * M_PI) + 1e-3f)  // radians; beyond a full turn is no wall
      throw Error(at(e), "<wall> arcExtent=" + std::to_string(w.arc_extent) + " is beyond a full turn (radians)");
    w.joined_start = e.Attribute("wallAtStart") != nullptr;
    w.joined_end = e.Attribute("wallAtEnd") != nullptr;
    w.line = e.GetLineNum();
    if (!(w.thickness > 0)) throw Error(at(e), "<wall> thickness must be positive");
    home_.walls.push_back(w);
  }

  void room(const XMLElement& e) {
    SweetHomeRoom r;
    r.level = text(e, "level");
    r.name = text(e, "name");
    r.floor_visible = flag(e, "floorVisible", true);
    r.ceiling_visible = flag(e, "ceilingVisible", true);
    r.has_floor_color = color(e, "floorColor", r.floor_color);
    r.has_ceiling_color = color(e, "ceilingColor", r.ceiling_color);
    r.line = e.GetLineNum();
    for (const XMLElement* p = e.FirstChildElement("point"); p; p = p->NextSiblingElement("point"))
      r.points.emplace_back(number(*p, "x", 0, true), number(*p, "y", 0, true));
    if (r.points.size() < 3)
      throw Error(at(e), "<room" + (r.name.empty() ? std::string() : " name='" + r.name + "'") + "> has " +
                             std::to_string(r.points.size()) + " point(s); a room polygon needs at least 3");
    home_.rooms.push_back(std::move(r));
  }

  void piece(const XMLElement& e, const std::string& group_level) {
    SweetHomePiece p;
    p.level = e.Attribute("level") ? text(e, "level") : group_level;
    p.catalog_id = text(e, "catalogId");
    p.name = text(e, "name");
    p.model = text(e, "model");
    p.x = number(e, "x", 0, true);
    p.y = number(e, "y", 0, true);
    p.elevation = number(e, "elevation", 0);
    p.angle = number(e, "angle", 0);
    p.pitch = number(e, "pitch", 0);
    p.roll = number(e, "roll", 0);
    p.width = number(e, "width", 0, true);
    p.depth = number(e, "depth", 0, true);
    p.height = number(e, "height", 0, true);
    p.mirrored = flag(e, "modelMirrored", false);
    p.visible = flag(e, "visible", true);
    p.door_or_window = std::strcmp(e.Name(), "doorOrWindow") == 0;
    p.staircase_cutout = text(e, "staircaseCutOutShape");
    p.line = e.GetLineNum();
    if (const char* rot = e.Attribute("modelRotation")) {
      char* s = const_cast<char*>(rot);
      for (float& m : p.model_rotation) {
        char* end = nullptr;
        m = std::strtof(s, &end);
        if (end == s || !std::isfinite(m)) throw Error(at(e), "modelRotation must be 9 numbers");
        s = end;
      }
    }
    p.has_color = color(e, "color", p.color);
    if (!(p.width > 0 && p.depth > 0 && p.height > 0))
      throw Error(at(e),
                  "<" + std::string(e.Name()) + " name='" + p.name + "'> needs a positive width, depth and height");
    home_.pieces.push_back(std::move(p));
  }

  void walk(const XMLElement& parent, const std::string& group_level) {
    for (const XMLElement* e = parent.FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string n = e->Name();
      if (n == "level")
        level(*e);
      else if (n == "wall")
        wall(*e);
      else if (n == "room")
        room(*e);
      else if (n == "pieceOfFurniture" || n == "doorOrWindow" || n == "light")
        piece(*e, group_level);
      else if (n == "furnitureGroup")  // members carry their absolute positions
        walk(*e, e->Attribute("level") ? text(*e, "level") : group_level);
    }
  }

 private:
  SweetHome& home_;
};

}  // namespace

int SweetHome::levelIndex(const std::string& id) const {
  if (levels.empty()) return -1;
  if (id.empty()) return 0;
  for (std::size_t i = 0; i < levels.size(); ++i)
    if (levels[i].id == id) return int(i);
  return -1;
}

float SweetHome::levelElevation(const std::string& id) const {
  const int i = levelIndex(id);
  return i < 0 ? 0.0f : levels[std::size_t(i)].elevation;
}

float SweetHome::levelHeight(const std::string& id) const {
  const int i = levelIndex(id);
  return i < 0 ? wall_height : levels[std::size_t(i)].height;
}

SweetHome parseSweetHomeXml(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(file + ":" + std::to_string(doc.ErrorLineNum()),
                std::string("malformed XML (") + doc.ErrorName() + ")");
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "home") != 0)
    throw Error(file, "not a Sweet Home 3D Home.xml (the root element is not <home>)");
  SweetHome home;
  home.file = file;
  Reader reader(home);
  home.wall_height = reader.number(*root, "wallHeight", 250);
  reader.walk(*root, "");
  auto check_level = [&](const std::string& id, int line, const char* what) {
    if (!id.empty() && home.levelIndex(id) < 0)
      throw Error(file + ":" + std::to_string(line),
                  std::string(what) + " on level '" + id + "', which the file does not define");
  };
  for (const auto& w : home.walls) check_level(w.level, w.line, "<wall>");
  for (const auto& r : home.rooms) check_level(r.level, r.line, "<room>");
  for (const auto& p : home.pieces) check_level(p.level, p.line, "a piece");
  return home;
}

std::vector<std::vector<Vec2>> parseSvgPath(const std::string& d, const std::string& where) {
  std::vector<std::vector<Vec2>> loops;
  std::size_t i = 0;
  auto skip = [&] {
    while (i < d.size() && (std::isspace(static_cast<unsigned char>(d[i])) || d[i] == ',')) ++i;
  };
  auto num = [&] {
    skip();
    const char* s = d.c_str() + i;
    char* end = nullptr;
    const float v = std::strtof(s, &end);
    if (end == s || !std::isfinite(v)) throw Error(where, "staircase cut-out shape '" + d + "' is not SVG path data");
    i += std::size_t(end - s);
    return v;
  };
  Vec2 cur(0, 0), start(0, 0);
  char cmd = 0;
  while (true) {
    skip();
    if (i >= d.size()) break;
    if (std::isalpha(static_cast<unsigned char>(d[i])))
      cmd = d[i++];
    else if (!cmd)
      throw Error(where, "staircase cut-out shape '" + d + "' does not start with a command");
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2 base = rel ? cur : Vec2(0, 0);
    switch (std::toupper(static_cast<unsigned char>(cmd))) {
      case 'M': {
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        start = cur;
        loops.push_back({cur});
        cmd = rel ? 'l' : 'L';  // further pairs are line-tos
        continue;
      }
      case 'L': {
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        break;
      }
      case 'H': cur.x() = (rel ? cur.x() : 0) + num(); break;
      case 'V': cur.y() = (rel ? cur.y() : 0) + num(); break;
      case 'C': {
        for (int k = 0; k < 4; ++k) num();
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        break;
      }
      case 'S':
      case 'Q': {
        num();
        num();
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        break;
      }
      case 'T': {
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        break;
      }
      case 'A': {
        for (int k = 0; k < 5; ++k) num();
        const float x = num(), y = num();
        cur = base + Vec2(x, y);
        break;
      }
      case 'Z':
        cur = start;
        cmd = 0;
        continue;
      default: throw Error(where, std::string("staircase cut-out shape: unknown SVG command '") + cmd + "'");
    }
    if (loops.empty()) loops.push_back({Vec2(0, 0)});
    loops.back().push_back(cur);
  }
  for (auto& l : loops)
    if (l.size() > 1 && (l.front() - l.back()).norm() < 1e-6f) l.pop_back();
  return loops;
}

}  // namespace emnav::assets
