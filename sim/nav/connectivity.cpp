#include "sim/nav/connectivity.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace emnav::sim {

namespace fs = std::filesystem;

namespace {

const std::string kSuffix = "_connectivity.json";

std::string entryName(const std::string& file, std::size_t i, const nlohmann::json& e) {
  std::string s = file + ": entry " + std::to_string(i);
  if (e.is_object() && e.contains("image_id") && e["image_id"].is_string())
    s += " (" + e["image_id"].get<std::string>() + ")";
  return s;
}

const nlohmann::json& field(const nlohmann::json& e, const char* key, const std::string& where) {
  auto it = e.find(key);
  if (it == e.end()) throw Error(where + ": missing field '" + key + "'");
  return *it;
}

std::vector<bool> boolList(const nlohmann::json& v, const char* key, std::size_t n, const std::string& where) {
  if (!v.is_array() || v.size() != n)
    throw Error(where + ": '" + key + "' must be a list of " + std::to_string(n) + " booleans");
  std::vector<bool> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (v[k].is_boolean())
      out[k] = v[k].get<bool>();
    else if (v[k].is_number_integer())
      out[k] = v[k].get<int>() != 0;
    else
      throw Error(where + ": '" + key + "'[" + std::to_string(k) + "] is not a boolean");
  }
  return out;
}

}  // namespace

std::string scanFromConnectivityFile(const fs::path& file) {
  std::string name = file.filename().string();
  if (name.size() > kSuffix.size() && name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
    return name.substr(0, name.size() - kSuffix.size());
  return file.stem().string();
}

std::string scanNameOfMesh(const std::filesystem::path& mesh) {
  const std::filesystem::path abs = std::filesystem::absolute(mesh).lexically_normal();
  if (abs.stem() == "house" && abs.has_parent_path() && !abs.parent_path().filename().empty())
    return abs.parent_path().filename().string();
  return mesh.stem().string();
}

fs::path connectivityPath(const fs::path& dir, const std::string& scan) { return dir / (scan + kSuffix); }
fs::path sidecarPath(const fs::path& dir, const std::string& scan) { return dir / (scan + "_graph.json"); }

Eigen::Matrix4f cameraPose(const Vec3& position) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  // Columns are the camera axes in world coordinates: x right (+x), y down (-z), z forward (+y).
  m.block<3, 3>(0, 0) << 1, 0, 0,  //
      0, 0, 1,                     //
      0, -1, 0;
  m.block<3, 1>(0, 3) = position;
  return m;
}

NavGraph parseConnectivity(const nlohmann::json& j, const std::string& file, const std::string& scan) {
  if (!j.is_array()) throw Error(file, "expected a list of viewpoints");
  const std::size_t n = j.size();
  struct Raw {
    NavNode node;
    std::vector<bool> unobstructed;
  };
  std::vector<Raw> raw(n);
  std::map<std::string, std::size_t> first_entry;  // image_id -> its entry
  for (std::size_t i = 0; i < n; ++i) {
    const auto& e = j[i];
    const std::string where = entryName(file, i, e);
    if (!e.is_object()) throw Error(where + ": not an object");
    const auto& id = field(e, "image_id", where);
    if (!id.is_string()) throw Error(where + ": 'image_id' is not a string");
    raw[i].node.id = id.get<std::string>();
    // Here, not in NavGraph, so that the message names the file (found by fuzzing).
    if (const auto [it, fresh] = first_entry.emplace(raw[i].node.id, i); !fresh)
      throw Error(where + ": 'image_id' repeats entry " + std::to_string(it->second) + "'s");
    const auto& pose = field(e, "pose", where);
    if (!pose.is_array() || pose.size() != 16) throw Error(where + ": 'pose' must be a list of 16 numbers");
    for (int k = 0; k < 16; ++k) {
      if (!pose[k].is_number()) throw Error(where + ": 'pose'[" + std::to_string(k) + "] is not a number");
      const float v = pose[k].get<float>();
      if (!std::isfinite(v)) throw Error(where + ": 'pose'[" + std::to_string(k) + "] is not finite");
      raw[i].node.pose(k / 4, k % 4) = v;  // row-major
    }
    raw[i].node.position = raw[i].node.pose.block<3, 1>(0, 3);
    const auto& inc = field(e, "included", where);
    if (!inc.is_boolean()) throw Error(where + ": 'included' is not a boolean");
    raw[i].node.included = inc.get<bool>();
    if (e.contains("height") && e["height"].is_number()) raw[i].node.height = e["height"].get<float>();
    raw[i].unobstructed = boolList(field(e, "unobstructed", where), "unobstructed", n, where);
  }
  // Official rule: included, with an unobstructed link to another included viewpoint.
  std::vector<int> remap(n, -1);
  std::vector<NavNode> nodes;
  for (std::size_t i = 0; i < n; ++i) {
    if (!raw[i].node.included) continue;
    bool linked = false;
    for (std::size_t k = 0; k < n && !linked; ++k)
      linked = k != i && raw[k].node.included && (raw[i].unobstructed[k] || raw[k].unobstructed[i]);
    if (!linked) continue;
    remap[i] = int(nodes.size());
    nodes.push_back(raw[i].node);
  }
  std::vector<std::pair<int, int>> edges;
  int asymmetric = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = i + 1; k < n; ++k) {
      if (remap[i] < 0 || remap[k] < 0) continue;
      if (raw[i].unobstructed[k] != raw[k].unobstructed[i]) ++asymmetric;
      if (raw[i].unobstructed[k] || raw[k].unobstructed[i]) edges.emplace_back(remap[i], remap[k]);
    }
  if (asymmetric > 0) spdlog::warn("{}: {} unobstructed links are one-way; treated as two-way", file, asymmetric);
  return NavGraph(scan, std::move(nodes), edges);
}

NavGraph readConnectivity(const fs::path& file, GraphSidecar* sidecar) {
  const std::string scan = scanFromConnectivityFile(file);
  NavGraph g = parseConnectivity(readJson(file), file.string(), scan);
  const fs::path side = sidecarPath(file.parent_path(), scan);
  if (!fs::exists(side)) return g;
  const nlohmann::json s = readJson(side);
  const std::string sfile = side.string();
  if (!s.is_object()) throw Error(sfile, "expected an object");
  std::vector<NavNode> nodes = g.nodes();
  if (s.contains("nodes")) {
    const auto& list = s["nodes"];
    if (!list.is_array()) throw Error(sfile, "'nodes' is not a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& e = list[i];
      const std::string where = sfile + ": nodes[" + std::to_string(i) + "]";
      if (!e.is_object() || !e.contains("image_id") || !e["image_id"].is_string())
        throw Error(where + ": needs a string 'image_id'");
      const int k = g.find(e["image_id"].get<std::string>());
      if (k < 0) continue;  // viewpoint without edges: not a node
      if (e.contains("room")) {
        if (!e["room"].is_number_integer()) throw Error(where + ": 'room' is not an integer");
        nodes[k].room = e["room"].get<int>();
      }
      if (e.contains("floor")) {
        if (!e["floor"].is_number_integer()) throw Error(where + ": 'floor' is not an integer");
        nodes[k].floor = e["floor"].get<int>();
      }
    }
  }
  if (sidecar) {
    sidecar->scene = s.value("scene", std::string());
    sidecar->params = s.value("params", nlohmann::json::object());
    sidecar->rooms.clear();
    if (s.contains("rooms") && s["rooms"].is_array())
      for (const auto& r : s["rooms"])
        sidecar->rooms.push_back({r.value("index", -1), r.value("name", std::string()), r.value("label", std::string()),
                                  r.value("level", 0)});
    sidecar->units = s.value("units", nlohmann::json());
  }
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : g.edges()) edges.emplace_back(e.a, e.b);
  return NavGraph(g.scan(), std::move(nodes), edges);
}

nlohmann::json connectivityToJson(const NavGraph& g) {
  nlohmann::json list = nlohmann::json::array();
  const int n = g.size();
  for (int i = 0; i < n; ++i) {
    const NavNode& v = g.node(i);
    nlohmann::json e;
    e["image_id"] = v.id;
    std::vector<float> pose(16);
    for (int k = 0; k < 16; ++k) pose[k] = v.pose(k / 4, k % 4);
    e["pose"] = pose;
    e["included"] = v.included;
    std::vector<bool> unob(std::size_t(n), false);
    for (const auto& nb : g.neighbors(i)) unob[nb.node] = true;
    // emnav has no separate visibility test: an unobstructed link is also a visible one.
    e["visible"] = unob;
    e["unobstructed"] = unob;
    e["height"] = v.height;
    list.push_back(std::move(e));
  }
  return list;
}

nlohmann::json sidecarToJson(const NavGraph& g, const GraphSidecar& extras) {
  nlohmann::json s;
  s["version"] = 1;
  s["scan"] = g.scan();
  s["scene"] = extras.scene;
  s["params"] = extras.params;
  nlohmann::json rooms = nlohmann::json::array();
  for (const auto& r : extras.rooms)
    rooms.push_back({{"index", r.index}, {"name", r.name}, {"label", r.label}, {"level", r.level}});
  s["rooms"] = rooms;
  if (!extras.units.is_null()) s["units"] = extras.units;
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& v : g.nodes()) nodes.push_back({{"image_id", v.id}, {"room", v.room}, {"floor", v.floor}});
  s["nodes"] = nodes;
  return s;
}

void writeGraph(const NavGraph& g, const fs::path& dir, const GraphSidecar& extras) {
  fs::create_directories(dir);
  writeJsonAtomic(connectivityPath(dir, g.scan()), connectivityToJson(g), -1);
  writeJsonAtomic(sidecarPath(dir, g.scan()), sidecarToJson(g, extras), 2);
}

std::map<std::string, NavGraphPtr> loadGraphs(const fs::path& dir, const std::vector<std::string>& scans) {
  std::map<std::string, NavGraphPtr> out;
  if (!fs::is_directory(dir)) throw Error(dir.string(), "not a directory of connectivity graphs");
  std::vector<fs::path> files;
  if (scans.empty()) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.size() > kSuffix.size() &&
          name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0)
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  } else {
    for (const auto& s : scans) {
      const fs::path f = connectivityPath(dir, s);
      if (!fs::exists(f)) throw Error(f.string(), "no connectivity graph for scan '" + s + "'");
      files.push_back(f);
    }
  }
  for (const auto& f : files) {
    auto g = std::make_shared<const NavGraph>(readConnectivity(f));
    out.emplace(g->scan(), std::move(g));
  }
  return out;
}

}  // namespace emnav::sim
