#include "assets/furniture_catalog.h"

#include "assets/core/error.h"
#include "assets/core/file_hash.h"
#include "assets/furniture_categories.h"
#include "assets/name_match.h"
#include "assets/zip_archive.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace emnav::assets {
namespace {

namespace fs = std::filesystem;

void appendUtf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6)), out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xE0 | (cp >> 12)), out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
  }
}

// Java's .properties format: `key=value`, `key: value` or `key value`; '#' and '!' start a
// comment line; a line ending in an odd number of backslashes goes on on the next; \uXXXX,
// \t, \n and \<char> escapes. The files are ISO-8859-1: bytes above 127 become UTF-8.
std::map<std::string, std::string> parseProperties(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line, logical;
  auto unescape = [](const std::string& s, std::size_t from, std::size_t to) {
    std::string r;
    for (std::size_t i = from; i < to; ++i) {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c != '\\' || i + 1 >= to) {
        if (c >= 0x80)
          appendUtf8(r, c);
        else
          r += char(c);
        continue;
      }
      const char e = s[++i];
      if (e == 'u' && i + 4 < to) {
        appendUtf8(r, unsigned(std::strtoul(s.substr(i + 1, 4).c_str(), nullptr, 16)));
        i += 4;
      } else {
        r += e == 't' ? '\t' : e == 'n' ? '\n' : e == 'r' ? '\r' : e;
      }
    }
    return r;
  };
  auto flush = [&](const std::string& l) {
    std::size_t i = l.find_first_not_of(" \t\f");
    if (i == std::string::npos || l[i] == '#' || l[i] == '!') return;
    std::size_t k = i;
    while (k < l.size() && l[k] != '=' && l[k] != ':' && l[k] != ' ' && l[k] != '\t') k += l[k] == '\\' ? 2 : 1;
    k = std::min(k, l.size());
    const std::string key = unescape(l, i, k);
    std::size_t v = l.find_first_not_of(" \t\f", k);
    if (v != std::string::npos && (l[v] == '=' || l[v] == ':')) v = l.find_first_not_of(" \t\f", v + 1);
    out[key] = v == std::string::npos ? "" : unescape(l, v, l.size());
  };
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::size_t slashes = 0;
    while (slashes < line.size() && line[line.size() - 1 - slashes] == '\\') ++slashes;
    const std::size_t first = line.find_first_not_of(" \t\f");
    const bool comment = logical.empty() && first != std::string::npos && (line[first] == '#' || line[first] == '!');
    if (!comment && slashes % 2 == 1) {  // continued: drop the backslash and the next line's indent
      logical += line.substr(0, line.size() - 1);
      continue;
    }
    if (!logical.empty()) {
      const std::size_t s = line.find_first_not_of(" \t\f");
      logical += s == std::string::npos ? "" : line.substr(s);
      flush(logical);
      logical.clear();
    } else {
      flush(line);
    }
  }
  if (!logical.empty()) flush(logical);
  return out;
}

bool truthy(const std::map<std::string, std::string>& p, const std::string& key) {
  auto it = p.find(key);
  return it != p.end() && it->second == "true";
}

// The tail of a catalog id ("eTeks#bed140x190" -> "bed140x190") with digits and separators as
// spaces, for a name that names no category.
std::string idWords(const std::string& id) {
  std::string t = id.substr(id.rfind('#') == std::string::npos ? 0 : id.rfind('#') + 1), out;
  for (char c : t) out += std::isalpha(static_cast<unsigned char>(c)) ? c : ' ';
  return out;
}

// Catalog categories whose pieces are no furniture of a home's rooms.
bool leftOut(const std::string& catalog_category, const std::string& category) {
  static const std::set<std::string> skipped = {"Doors and windows", "Staircases", "People",
                                                "Vehicles",          "Exterior",   "Miscellaneous"};
  return skipped.count(catalog_category) || category == "car" || category == "garage door";
}

// The version Debian installed of `package`, from dpkg's status file ("" when not found).
std::string debianVersion(const std::string& package) {
  std::ifstream f("/var/lib/dpkg/status");
  std::string line;
  bool in = false;
  while (std::getline(f, line)) {
    if (line.rfind("Package: ", 0) == 0) in = line.substr(9) == package;
    if (in && line.rfind("Version: ", 0) == 0) return line.substr(9);
  }
  return "";
}

}  // namespace

std::vector<CatalogModel> parseCatalogProperties(const std::string& text, int library, const std::string& where) {
  const auto p = parseProperties(text);
  std::vector<CatalogModel> out;
  for (int n = 1;; ++n) {
    const std::string k = "#" + std::to_string(n);
    if (!p.count("id" + k) && !p.count("name" + k)) break;
    auto get = [&](const char* f) {
      auto it = p.find(f + k);
      return it == p.end() ? std::string() : it->second;
    };
    CatalogModel m;
    m.library = library, m.id = get("id"), m.name = get("name"), m.entry = get("model"), m.creator = get("creator");
    const std::string label = where + ": model " + std::to_string(n) + " ('" + m.name + "')";
    if (m.entry.empty()) throw Error(label, "has no model entry (model" + k + ")");
    while (!m.entry.empty() && m.entry.front() == '/') m.entry.erase(0, 1);
    float* sizes[3] = {&m.width, &m.depth, &m.height};
    const char* keys[3] = {"width", "depth", "height"};
    for (int s = 0; s < 3; ++s) {
      const std::string v = get(keys[s]);
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(x) || x <= 0)
        throw Error(label, std::string(keys[s]) + k + " is not a positive number: '" + v + "'");
      *sizes[s] = float(x / 100.0);  // centimetres
    }
    const std::string rot = get("modelRotation");
    if (!rot.empty()) {
      std::istringstream r(rot);
      for (float& v : m.model_rotation)
        if (!(r >> v)) throw Error(label, "modelRotation" + k + " is not 9 numbers: '" + rot + "'");
    }
    if (truthy(p, "doorOrWindow" + k) || !get("staircaseCutOutShape").empty()) continue;
    m.category = furnitureCategoryFromName(m.name);
    if (m.category.empty()) m.category = furnitureCategoryFromName(idWords(m.id));
    if (m.category.empty() || leftOut(get("category"), m.category)) continue;
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<fs::path> defaultFurnitureLibraries() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("EMNAV_FURNITURE_CATALOGS")) {
    std::istringstream in(env);
    for (std::string p; std::getline(in, p, ':');)
      if (!p.empty()) out.emplace_back(p);
    return out;
  }
  std::error_code ec;
  if (fs::exists("/usr/share/sweethome3d/sweethome3d.jar", ec))
    out.emplace_back("/usr/share/sweethome3d/sweethome3d.jar");
  std::vector<fs::path> libs;
  for (const auto& e : fs::directory_iterator("/usr/share/sweethome3d/furniture", ec))
    if (e.path().extension() == ".sh3f") libs.push_back(e.path());
  std::sort(libs.begin(), libs.end());  // directory order differs between machines
  out.insert(out.end(), libs.begin(), libs.end());
  return out;
}

FurnitureCatalog loadFurnitureCatalog(const std::vector<fs::path>& paths) {
  FurnitureCatalog cat;
  for (const fs::path& path : paths) {
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    const ZipArchive zip(path);
    const bool jar = path.extension() == ".jar";
    const std::string entry =
        jar ? "com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties" : "PluginFurnitureCatalog.properties";
    if (!zip.has(entry)) throw Error(path.string(), "no " + entry + ": not a Sweet Home 3D furniture catalog");
    const std::string text = zip.read(entry);
    const auto head = parseProperties(text);
    CatalogLibrary lib;
    lib.path = path;
    auto field = [&](const char* k, const std::string& dflt) {
      auto it = head.find(k);
      return it == head.end() ? dflt : it->second;
    };
    lib.name = field("name", jar ? "Sweet Home 3D default catalog" : path.stem().string());
    lib.version = jar ? debianVersion("sweethome3d") : field("version", "");
    if (lib.version.empty()) lib.version = "unknown";
    lib.license = field("license", jar ? "GPL-2.0-or-later (Sweet Home 3D)" : "");
    lib.hash = fileHash(path);
    const int index = int(cat.libraries.size());
    cat.libraries.push_back(lib);
    for (auto& m : parseCatalogProperties(text, index, path.string())) cat.models.push_back(std::move(m));
  }
  for (std::size_t i = 0; i < cat.models.size(); ++i) cat.by_category[cat.models[i].category].push_back(int(i));
  return cat;
}

const char* furnitureCatalogInstallHint() {
  return "no Sweet Home 3D furniture catalog found: apt-get install sweethome3d sweethome3d-furniture (or set "
         "EMNAV_FURNITURE_CATALOGS)";
}

}  // namespace emnav::assets
