#include "sim/episodes/task_house_io.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/importer.h"
#include "assets/semantics.h"
#include "sim/nav/graph_builder.h"
#include "sim/nav/house_graph_settings.h"
#include "sim/tasks/task_json.h"

#include <algorithm>

namespace emnav::sim {

namespace fs = std::filesystem;

nlohmann::json mergeHousesIndex(const fs::path& dir, const std::vector<nlohmann::json>& added,
                                const std::function<bool(const nlohmann::json& house)>& keep) {
  const fs::path file = dir / "houses.json";
  nlohmann::json index = nlohmann::json::object();
  std::error_code ec;
  if (fs::exists(file, ec)) {
    index = readJson(file);
    if (!index.is_object() || !index.contains("houses") || !index["houses"].is_array()) {
      nlohmann::json houses = nlohmann::json::array();
      for (const auto& h : listHouses(dir))
        houses.push_back({{"name", h.scan}, {"dir", fs::relative(h.dir, dir).string()}, {"split", h.split}});
      index = {{"houses", houses}};
    }
  }
  nlohmann::json houses = nlohmann::json::array();
  for (const auto& h : index.value("houses", nlohmann::json::array())) {
    const bool replaced = std::any_of(added.begin(), added.end(), [&](const nlohmann::json& a) {
      return a.value("name", "") == h.value("name", "");
    });
    if (!replaced && keep(h)) houses.push_back(h);
  }
  for (const auto& a : added) houses.push_back(a);
  nlohmann::json splits = {
      {"train", nlohmann::json::array()}, {"val_unseen", nlohmann::json::array()}, {"test", nlohmann::json::array()}};
  for (const auto& h : houses) {
    const std::string split = h.value("split", "train");
    if (!splits.contains(split))
      throw Error(file.string(), "house '" + h.value("name", "") + "': unknown split '" + split + "'");
    splits[split].push_back(h.value("name", ""));
  }
  index["houses"] = houses;
  index["splits"] = splits;
  return index;
}

std::vector<HouseRef> listHouses(const fs::path& dir) {
  std::vector<HouseRef> out;
  const fs::path index = dir / "houses.json";
  std::error_code ec;
  if (fs::exists(index, ec)) {
    const nlohmann::json j = readJson(index);
    const std::string file = index.string();
    if (j.is_object() && j.contains("splits")) {
      const auto& sp = j["splits"];
      if (!sp.is_object()) throw Error(file, "field 'splits': expected an object {split: [names]}");
      for (auto it = sp.begin(); it != sp.end(); ++it) {
        if (!it.value().is_array()) throw Error(file, "field 'splits." + it.key() + "': expected a list of names");
        for (const auto& n : it.value()) {
          if (!n.is_string()) throw Error(file, "field 'splits." + it.key() + "': expected names (strings)");
          out.push_back({n.get<std::string>(), it.key(), dir / n.get<std::string>()});
        }
      }
    } else {
      const nlohmann::json& list = j.is_object() && j.contains("houses") ? j["houses"] : j;
      expectList(list, file);
      for (std::size_t i = 0; i < list.size(); ++i) {
        EntryReader r(list[i], file, i);
        HouseRef h;
        h.scan = r.has("name") ? r.str("name") : r.has("scan") ? r.str("scan") : r.str("id");
        h.split = r.has("split") ? r.str("split") : "train";
        h.dir = dir / (r.has("dir") ? r.str("dir") : r.has("path") ? r.str("path") : h.scan);
        out.push_back(std::move(h));
      }
    }
  } else {
    std::vector<std::string> names;
    if (fs::is_directory(dir, ec))
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory() && fs::exists(e.path() / "house.glb")) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    const std::size_t n = names.size();
    const std::size_t n_train = std::max<std::size_t>(1, (n * 70 + 50) / 100);
    const std::size_t n_val = (n - std::min(n, n_train) + 1) / 2;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back({names[i], i < n_train ? "train" : i < n_train + n_val ? "val_unseen" : "test", dir / names[i]});
  }
  if (out.empty()) throw Error(dir.string(), "no houses (no houses.json and no subfolder with house.glb)");
  for (const auto& h : out)
    if (h.split != "train" && h.split != "val_unseen" && h.split != "test")
      throw Error((dir / "houses.json").string(),
                  "house '" + h.scan + "': split '" + h.split + "' is not train, val_unseen or test");
  return out;
}

LoadedHouse loadTaskHouse(const HouseRef& ref, const fs::path& houses_dir, const fs::path& graphs_dir,
                          const VisibilityConfig& vis) {
  LoadedHouse out;
  TaskHouse& h = out.house;
  h.scan = ref.scan;
  h.split = ref.split;
  const fs::path mesh = ref.dir / "house.glb";
  auto scene = std::make_shared<assets::Scene>(assets::loadScene(mesh));
  h.object_color = readObjectColors(assets::sidecarPath(mesh), *scene);
  h.scene = scene;
  std::vector<fs::path> candidates;
  if (!graphs_dir.empty()) candidates.push_back(connectivityPath(graphs_dir, ref.scan));
  candidates.push_back(connectivityPath(ref.dir, ref.scan));
  candidates.push_back(connectivityPath(houses_dir / "graphs", ref.scan));
  std::error_code ec;
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) {
      h.graph = std::make_shared<const NavGraph>(readConnectivity(c, &out.sidecar));
      break;
    }
  if (!h.graph) {
    GraphBuilderConfig gc;
    gc.scan = ref.scan;
    applyHouseGraphSettings(mesh, gc);
    h.graph = std::make_shared<const NavGraph>(buildNavGraph(*scene, gc));
    out.sidecar = makeSidecar(*scene, gc);
    out.built = true;
  }
  if (h.graph->scan() != ref.scan)
    throw Error(mesh.string(), "graph scan '" + h.graph->scan() + "' does not match house '" + ref.scan + "'");
  computeVisibility(h, vis);
  return out;
}

}  // namespace emnav::sim
