#include "assets/semantics.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/node_names.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <unordered_map>

namespace emnav::assets {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path sidecarPath(const fs::path& mesh) {
  fs::path p = mesh;
  p += ".semantics.json";
  return p;
}

namespace {

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// Contiguous runs [first, last) of the triangles of each object, in triangle order.
std::vector<std::vector<std::pair<std::size_t, std::size_t>>> objectRuns(const Scene& s) {
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> runs(s.objects.size());
  const std::size_t n = s.triangle_object.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && s.triangle_object[j] == s.triangle_object[i]) ++j;
    const int obj = s.triangle_object[i];
    if (obj > 0 && std::size_t(obj) <= s.objects.size()) runs[std::size_t(obj - 1)].emplace_back(i, j);
    i = j;
  }
  return runs;
}

// Field access with errors that name the file, the entry and the field.
class Entry {
 public:
  Entry(const json& j, std::string file, std::string where) : j_(j), file_(std::move(file)), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "expected an object");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(file_, where_ + (field.empty() ? "" : "." + field) + ": " + problem);
  }
  bool has(const char* f) const { return j_.contains(f) && !j_.at(f).is_null(); }
  const json& at(const char* f) const { return j_.at(f); }
  std::string str(const char* f, const std::string& def, bool required = false) const {
    if (!has(f)) {
      if (required) fail(f, "missing (a string is required)");
      return def;
    }
    if (!j_.at(f).is_string()) fail(f, "expected a string, got " + j_.at(f).dump());
    return j_.at(f).get<std::string>();
  }
  long integer(const char* f, long def) const {
    if (!has(f)) return def;
    const json& v = j_.at(f);
    if (!v.is_number_integer()) fail(f, "expected an integer, got " + v.dump());
    return v.get<long>();
  }
  float number(const char* f, float def) const {
    if (!has(f)) return def;
    const json& v = j_.at(f);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(f, "expected a finite number, got " + v.dump());
    return v.get<float>();
  }
  const std::string& where() const { return where_; }

 private:
  const json& j_;
  std::string file_, where_;
};

}  // namespace

json semanticsToJson(const Scene& scene) {
  json j;
  j["version"] = 1;
  j["source"] = scene.source;
  // The mesh's vertex colours are baked light (Scene::light), not material colours.
  if (!scene.light.empty()) j["vertex_light"] = true;
  const auto nodes = exportNodeNames(scene);
  const auto runs = objectRuns(scene);
  json objects = json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    json e;
    e["id"] = o.id;
    e["name"] = o.name.empty() ? nodes[i] : o.name;
    e["category"] = std::size_t(o.category) < scene.categories.size() ? scene.categories[std::size_t(o.category)]
                                                                      : std::string("unknown");
    e["region"] = o.region;
    e["node"] = nodes[i];
    json tr = json::array();
    for (const auto& [a, b] : runs[i]) tr.push_back(json::array({a, b}));
    e["triangles"] = tr;
    if (!o.bounds.empty()) e["bbox"] = json::array({vec(o.bounds.min), vec(o.bounds.max)});
    objects.push_back(std::move(e));
  }
  j["objects"] = std::move(objects);
  json regions = json::array();
  for (const Region& r : scene.regions) {
    json e;
    e["id"] = r.id;
    e["label"] = r.label;
    e["name"] = r.name;
    e["level"] = r.level;
    e["floor_z"] = r.floor_z;
    e["height"] = r.height;
    if (!r.zone.empty()) e["zone"] = r.zone;  // only where the file groups its rooms
    json poly = json::array();
    for (const Vec2& p : r.polygon) poly.push_back(json::array({p.x(), p.y()}));
    e["polygon"] = std::move(poly);
    e["area"] = r.area();  // informational; not read back
    regions.push_back(std::move(e));
  }
  j["regions"] = std::move(regions);
  return j;
}

void writeSemantics(const Scene& scene, const fs::path& path) { writeJsonAtomic(path, semanticsToJson(scene)); }

std::vector<Region> readRegions(const json& arr, const std::string& file) {
  std::vector<Region> regions;
  if (!arr.is_array()) throw Error(file, "regions: expected an array");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    Entry e(arr[i], file, "regions[" + std::to_string(i) + "]");
    Region r;
    r.id = int(i);
    if (e.has("id") && e.integer("id", long(i)) != long(i))
      e.fail("id", "expected " + std::to_string(i) + " (region ids are their positions in the list)");
    r.label = e.str("label", "", true);
    r.name = e.str("name", r.label + "_" + std::to_string(i));
    r.level = int(e.integer("level", 0));
    r.floor_z = e.number("floor_z", 0.0f);
    r.height = e.number("height", 2.7f);
    if (!(r.height > 0.0f)) e.fail("height", "must be positive");
    r.zone = e.str("zone", "");
    if (!e.has("polygon")) e.fail("polygon", "missing (a list of at least 3 [x, y] points is required)");
    const json& poly = e.at("polygon");
    if (!poly.is_array() || poly.size() < 3) e.fail("polygon", "expected a list of at least 3 [x, y] points");
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const json& p = poly[k];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() ||
          !std::isfinite(p[0].get<double>()) || !std::isfinite(p[1].get<double>()))
        e.fail("polygon[" + std::to_string(k) + "]", "expected [x, y] with finite numbers, got " + p.dump());
      r.polygon.emplace_back(p[0].get<float>(), p[1].get<float>());
    }
    if (r.area() <= 0.0f) e.fail("polygon", "has zero area");
    regions.push_back(std::move(r));
  }
  return regions;
}

void applySemantics(const json& sidecar, const std::string& file, const std::vector<std::string>& node_of_triangle,
                    Scene& scene) {
  if (!sidecar.is_object()) throw Error(file, "expected a JSON object with \"objects\" and \"regions\"");
  if (sidecar.contains("version") && !(sidecar["version"].is_number_integer() && sidecar["version"].get<int>() == 1))
    throw Error(file, "version: unsupported sidecar version " + sidecar["version"].dump() + " (expected 1)");
  const std::size_t ntri = scene.triangles.size();

  // Regions first: objects refer to them by index.
  std::vector<Region> regions;
  if (sidecar.contains("regions")) regions = readRegions(sidecar["regions"], file);

  if (sidecar.contains("objects")) {
    const json& arr = sidecar["objects"];
    if (!arr.is_array()) throw Error(file, "objects: expected an array");
    // Node name -> its triangles (runs in import order).
    std::unordered_map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> node_runs;
    for (std::size_t i = 0; i < node_of_triangle.size() && i < ntri;) {
      std::size_t j = i + 1;
      while (j < ntri && j < node_of_triangle.size() && node_of_triangle[j] == node_of_triangle[i]) ++j;
      if (!node_of_triangle[i].empty()) node_runs[node_of_triangle[i]].emplace_back(i, j);
      i = j;
    }
    std::vector<int> owner(ntri, 0);  // sidecar object id per triangle
    std::vector<Object> objects;
    std::vector<std::string> categories = {"unknown"};
    auto categoryIndex = [&](const std::string& c) {
      for (std::size_t k = 0; k < categories.size(); ++k)
        if (categories[k] == c) return int(k);
      categories.push_back(c);
      return int(categories.size()) - 1;
    };
    for (std::size_t i = 0; i < arr.size(); ++i) {
      Entry e(arr[i], file, "objects[" + std::to_string(i) + "]");
      Object o;
      o.id = int(i) + 1;
      if (e.has("id") && e.integer("id", o.id) != o.id)
        e.fail("id", "expected " + std::to_string(o.id) + " (object ids are 1-based positions in the list)");
      const std::string node = e.str("node", "");
      o.name = e.str("name", node.empty() ? "object_" + std::to_string(o.id) : node);
      o.category = categoryIndex(e.str("category", "unknown"));
      o.region = int(e.integer("region", -1));
      if (o.region < -1 || o.region >= int(regions.size()))
        e.fail("region", "index " + std::to_string(o.region) + " out of range (the sidecar has " +
                             std::to_string(regions.size()) + " regions)");
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      auto it = node.empty() ? node_runs.end() : node_runs.find(node);
      if (it != node_runs.end()) {
        runs = it->second;
      } else if (e.has("triangles")) {
        const json& tr = e.at("triangles");
        if (!tr.is_array()) e.fail("triangles", "expected a list of [first, last_exclusive] ranges");
        for (std::size_t k = 0; k < tr.size(); ++k) {
          const json& r = tr[k];
          if (!r.is_array() || r.size() != 2 || !r[0].is_number_unsigned() || !r[1].is_number_unsigned() ||
              r[0].get<std::size_t>() > r[1].get<std::size_t>())
            e.fail("triangles[" + std::to_string(k) + "]", "expected [first, last_exclusive], got " + r.dump());
          if (r[1].get<std::size_t>() > ntri)
            e.fail("triangles[" + std::to_string(k) + "]",
                   "range " + r.dump() + " beyond the mesh's " + std::to_string(ntri) + " triangles");
          runs.emplace_back(r[0].get<std::size_t>(), r[1].get<std::size_t>());
        }
      } else if (!node.empty()) {
        e.fail("node", "no node named '" + node + "' in the mesh (and no \"triangles\" ranges)");
      } else {
        e.fail("node", "missing: an object needs \"node\" or \"triangles\"");
      }
      for (const auto& [a, b] : runs)
        for (std::size_t t = a; t < b; ++t) {
          if (owner[t] != 0)
            e.fail("triangles", "triangle " + std::to_string(t) + " already belongs to objects[" +
                                    std::to_string(owner[t] - 1) + "]");
          owner[t] = o.id;
        }
      objects.push_back(std::move(o));
    }
    // Triangles the sidecar does not mention keep their node-derived object (renumbered).
    std::unordered_map<int, int> kept;
    for (std::size_t t = 0; t < ntri; ++t) {
      if (owner[t] != 0) continue;
      const int old = scene.triangle_object[t];
      if (old <= 0) continue;
      auto [it, fresh] = kept.emplace(old, 0);
      if (fresh) {
        Object o = scene.objects[std::size_t(old - 1)];
        o.id = int(objects.size()) + 1;
        o.category = categoryIndex(scene.categories[std::size_t(o.category)]);
        o.region = -1;
        objects.push_back(o);
        it->second = o.id;
      }
      owner[t] = it->second;
    }
    scene.objects = std::move(objects);
    scene.categories = std::move(categories);
    scene.triangle_object = std::move(owner);
  } else {
    for (auto& o : scene.objects) o.region = -1;
  }
  scene.regions = std::move(regions);
  computeObjectBounds(scene);
  assignRegions(scene);
}

}  // namespace emnav::assets
