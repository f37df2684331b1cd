#include "assets/node_names.h"

#include "assets/furniture_categories.h"

#include <algorithm>
#include <cctype>
#include <unordered_set>

namespace emnav::assets {
namespace {

bool isDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// IFC GUIDs are 22 characters of [0-9A-Za-z_$]; exporters also append hex hashes.
bool looksLikeId(const std::string& s) {
  if (s.size() >= 16) {
    int digits = 0;
    for (unsigned char c : s) digits += std::isdigit(c) != 0;
    if (digits >= 2) return true;
  }
  return false;
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// IFC entity (without the "Ifc" prefix, lower case) -> category.
std::string ifcCategory(const std::string& entity) {
  static const std::pair<const char*, const char*> table[] = {{"wallstandardcase", "wall"},
                                                              {"wallelementedcase", "wall"},
                                                              {"curtainwall", "wall"},
                                                              {"wall", "wall"},
                                                              {"slab", "slab"},
                                                              {"roof", "roof"},
                                                              {"door", "door"},
                                                              {"window", "window"},
                                                              {"stairflight", "stairs"},
                                                              {"stair", "stairs"},
                                                              {"ramp", "ramp"},
                                                              {"rampflight", "ramp"},
                                                              {"railing", "railing"},
                                                              {"column", "column"},
                                                              {"beam", "beam"},
                                                              {"covering", "covering"},
                                                              {"plate", "plate"},
                                                              {"member", "member"},
                                                              {"footing", "footing"},
                                                              {"pile", "pile"},
                                                              {"furnishingelement", "furniture"},
                                                              {"furniture", "furniture"},
                                                              {"site", "terrain"},
                                                              {"space", "space"},
                                                              {"opening", "opening"},
                                                              {"openingelement", "opening"},
                                                              {"flowterminal", "fixture"},
                                                              {"sanitaryterminal", "fixture"},
                                                              {"lightfixture", "light"},
                                                              {"buildingelementproxy", "object"},
                                                              {"chimney", "chimney"},
                                                              {"shadingdevice", "shading"}};
  for (const auto& [k, v] : table)
    if (entity == k) return v;
  return entity;
}

// Node names that say nothing about what the geometry is.
bool isGeneric(const std::string& cat) {
  static const std::unordered_set<std::string> generic = {"",
                                                          "mesh",
                                                          "meshes",
                                                          "object",
                                                          "objects",
                                                          "node",
                                                          "nodes",
                                                          "root",
                                                          "rootnode",
                                                          "root_node",
                                                          "scene",
                                                          "defaultobject",
                                                          "default",
                                                          "group",
                                                          "model",
                                                          "geometry",
                                                          "primitive",
                                                          "primitives",
                                                          "polygon",
                                                          "polysurface",
                                                          "g",
                                                          "o",
                                                          "obj",
                                                          "shape",
                                                          "sketchup",
                                                          "untitled",
                                                          "unnamed",
                                                          "noname",
                                                          "null",
                                                          "emnav_scene",
                                                          "mappeditem",
                                                          "ifcmappeditem",
                                                          "relaggregates",
                                                          "relcontainedinspatialstructure"};
  return generic.count(cat) > 0;
}

}  // namespace

std::string categoryFromNodeName(const std::string& node_name) {
  std::string name = node_name;
  // assimp's FBX pivot helpers: "Chair_$AssimpFbx$_Translation" -> "Chair".
  if (auto p = name.find("_$AssimpFbx$"); p != std::string::npos) return "";
  if (!name.empty() && (name[0] == '$' || name[0] == '<')) return "";  // "$RelAggregates", "<PLYRoot>"
  if (name.size() > 3 && name.compare(0, 3, "Ifc") == 0 && std::isupper(static_cast<unsigned char>(name[3]))) {
    const std::string entity =
        lower(name.substr(3, name.find('_') == std::string::npos ? std::string::npos : name.find('_') - 3));
    if (entity == "mappeditem" || entity == "building" || entity == "buildingstorey" || entity == "project") return "";
    const std::string category = ifcCategory(entity);
    // IfcFurnishingElement_<Name>_<GlobalId>: the element's name says what it is
    // ("Doppelbett" -> bed); names no category has stay generic furniture.
    const std::size_t first = name.find('_');
    if (category == "furniture" && first != std::string::npos && name.size() > first + 24) {
      const std::string element = furnitureCategoryFromName(name.substr(first + 1, name.size() - 23 - first - 1));
      if (!element.empty()) return element;
    }
    return category;
  }
  // Split into words at separators and lower->upper camelCase boundaries.
  std::vector<std::string> words;
  std::string cur;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      if (!cur.empty()) words.push_back(cur), cur.clear();
      continue;
    }
    if (!cur.empty() && std::isupper(c) && std::islower(static_cast<unsigned char>(cur.back())))
      words.push_back(cur), cur.clear();
    // Digits glued to letters ("chair3") start a new word so they can be dropped.
    if (!cur.empty() && (std::isdigit(c) != 0) != (std::isdigit(static_cast<unsigned char>(cur.back())) != 0))
      words.push_back(cur), cur.clear();
    cur += char(c);
  }
  if (!cur.empty()) words.push_back(cur);
  // Drop trailing numbers, ids and words that name the node's role rather than the thing
  // ("chair_01_02", "Chair_primitive0", "Table_mesh", "Lamp-geo").
  static const std::unordered_set<std::string> role = {"primitive", "prim", "mesh",  "geo", "geom", "geometry", "shape",
                                                       "obj",       "node", "group", "grp", "lod",  "part"};
  while (!words.empty() &&
         (isDigits(words.back()) || looksLikeId(words.back()) || (words.size() > 1 && role.count(lower(words.back())))))
    words.pop_back();
  std::string out, prev;
  for (const auto& w : words) {
    if (isDigits(w)) continue;       // "Chair_3_Leg" -> "chair_leg"
    if (lower(w) == prev) continue;  // Blender's "<object>_<mesh>": "Cube_Cube.001" -> "cube"
    prev = lower(w);
    if (!out.empty()) out += '_';
    out += lower(w);
  }
  if (isGeneric(out)) return "";
  return out;
}

std::vector<std::string> exportNodeNames(const Scene& scene) {
  std::vector<std::string> names(scene.objects.size());
  std::unordered_set<std::string> used = {kUnassignedNode};
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    std::string n = o.name;
    for (auto& c : n)
      if (std::isspace(static_cast<unsigned char>(c)) || c == '#') c = '_';
    if (n.empty()) {
      const std::string cat =
          o.category > 0 && std::size_t(o.category) < scene.categories.size() ? scene.categories[o.category] : "object";
      n = cat + "_" + std::to_string(o.id);
    }
    if (used.count(n)) {
      std::string base = n + "_" + std::to_string(o.id);
      n = base;
      for (int k = 2; used.count(n); ++k) n = base + "_" + std::to_string(k);
    }
    used.insert(n);
    names[i] = n;
  }
  return names;
}

}  // namespace emnav::assets
