// `emnav import SRC --out DIR/NAME`: a user's mesh becomes a house folder like the ones
// `emnav gen-houses` writes, so that graph, gen-tasks, features, train, rollout and render take
// it unchanged:
//   DIR/NAME/house.glb (+ house.glb.semantics.json)  the scene in emnav's frame, with the rooms
//                      the mesh names itself (assets/named_regions.h) and its objects
//   DIR/NAME/house.json  where it came from, its rooms, levels, footprint, warnings
//   DIR/NAME/plan.png    a top-down view cut 1.5 m above the lowest floor, rooms outlined
//   DIR/NAME/plan_<L>.png the same for each higher storey L (the rooms' levels)
//   DIR/houses.json      the house added (or replaced) with its --split; other houses kept
// --regions FILE gives the rooms instead (the sidecar's regions list, assets/semantics.h).
// Sweet Home 3D homes (.sh3d, or a bare Home.xml with the catalog's models) are built by
// assets/sweethome_scene.h, their rooms from the room polygons.
// A mesh that names no rooms gets rooms segmented from its walkable floor (room_N, type unknown:
// tools/import_rooms.h); --segment-rooms segments them even so, and scores the segments against
// the rooms withheld. A room whose name gives no type gets the type of its contents
// (assets/room_contents.h); --withhold-room-names types them all so, and scores it.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/semantics.h"
#include "assets/sweethome_scene.h"
#include "render/image_io.h"
#include "render/plan_view.h"
#include "sim/episodes/task_house_io.h"
#include "sim/nav/house_graph_settings.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/import_rooms.h"

#include <nlohmann/json.hpp>

#include <map>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct ImportCmdOptions {
  std::string src, out, split = "train", up = "auto", regions, catalog;
  float scale = 1.0f;
  bool force = false, segment_rooms = false, withhold_room_names = false;
};

// One plan per storey (the rooms' levels; one when there are no rooms), each cut 1.5 m above
// its floor so that the storey above and the roof do not hide it: plan.png for the lowest (the
// rollout maps' base), plan_<level>.png for the others.
struct StoreyPlan {
  std::string file;
  float floor_z;
  render::ImageRGB image;
};
std::vector<StoreyPlan> storeyPlans(const assets::Scene& scene, const render::Renderer& renderer,
                                    const render::MapTransform& T) {
  std::map<int, float> floors;  // level -> its lowest room floor
  for (const auto& r : scene.regions) {
    auto [it, fresh] = floors.emplace(r.level, r.floor_z);
    if (!fresh) it->second = std::min(it->second, r.floor_z);
  }
  if (floors.empty()) floors.emplace(0, scene.bounds().min.z());
  std::vector<StoreyPlan> out;
  for (const auto& [level, z] : floors) {
    const std::string file = out.empty() ? "plan.png" : "plan_" + std::to_string(level) + ".png";
    // An upper storey's plan shows it alone: what lies more than 0.3 m below its floor is blank.
    out.push_back({file, z, render::renderPlanView(renderer, T, z + 1.5f, out.empty() ? 1e30f : 1.8f)});
  }
  return out;
}

void runImport(const ImportCmdOptions& o) {
  const fs::path out(o.out);
  const std::string name = out.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw Error(o.out, "--out must name the house folder (DIR/NAME), e.g. houses/my_flat");
  std::error_code ec;
  if (fs::exists(out, ec) && !o.force) throw Error(o.out, "exists (--force replaces it)");
  assets::ImportOptions io;
  io.up = o.up;
  io.scale = o.scale;
  io.log_warnings = false;
  std::vector<std::string> warnings;
  assets::Scene loaded;
  nlohmann::json levels_info;  // a Sweet Home 3D home's levels, hidden ones marked
  nlohmann::json sh3d_info;
  if (assets::isSweetHomeFile(o.src)) {
    assets::SweetHomeImport home = assets::loadSweetHome(o.src, o.catalog, &warnings);
    loaded = std::move(home.scene);
    for (const auto& l : home.levels)
      levels_info.push_back(
          {{"name", l.name}, {"elevation", l.elevation}, {"height", l.height}, {"visible", l.visible}});
    sh3d_info = {
        {"rooms_in_file", home.rooms_in_file},           {"rooms_floorless", home.rooms_floorless},
        {"pieces_in_file", home.pieces_in_file},         {"models_missing", home.models_missing},
        {"footprints_checked", home.footprints_checked}, {"footprints_off_by_more_than_2cm", home.footprints_off},
        {"footprint_worst_m", home.footprint_worst}};
  } else {
    loaded = assets::loadScene(o.src, io, &warnings);
  }
  if (!o.regions.empty()) {
    const nlohmann::json j = readJson(o.regions);
    if (!j.is_object() || !j.contains("regions"))
      throw Error(o.regions, "expected {\"regions\": [...]} (the semantics sidecar's regions list)");
    loaded.regions = assets::readRegions(j["regions"], o.regions);  // in place of the mesh's own
    for (auto& object : loaded.objects) object.region = -1;         // which were the mesh's rooms
    assets::assignRegions(loaded);
  }
  nlohmann::json segmentation;  // null unless the rooms were segmented
  std::vector<std::string> segmentation_lines;
  if (o.segment_rooms || loaded.regions.empty())
    segmentation = segmentImportedRooms(
        loaded, o.segment_rooms ? "--segment-rooms: the file's own rooms withheld" : "the mesh names no rooms",
        &segmentation_lines);
  std::vector<std::string> typing_lines;
  const nlohmann::json room_types = typeRoomsByContents(loaded, o.withhold_room_names, &typing_lines);
  const assets::ScenePtr scene = std::make_shared<const assets::Scene>(std::move(loaded));
  std::size_t upward = 0;  // floors: faces that point up
  for (std::size_t t = 0; t < scene->triangleCount(); ++t) upward += scene->faceNormal(t).z() > 0.7f;
  if (upward == 0)
    warnings.push_back(o.src +
                       ": no upward-facing surface, so no floor to stand on (`emnav graph` will fail; is the "
                       "up axis right? try --up y or --up z)");
  if (scene->regions.empty())
    warnings.push_back(o.src +
                       ": no rooms found (no IFC spaces, no room_<Name> / floor_<Name> nodes, no walkable floor to "
                       "segment): the house has no regions, so episodes cannot name rooms");

  // Plan: MapTransform::plan, so that rollout maps draw over it; fewer pixels for big scenes.
  const assets::Aabb b = scene->bounds();
  const Eigen::Vector2f lo(b.min.x(), b.min.y()), hi(b.max.x(), b.max.y());
  const float extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const float ppm = extent <= 60.0f ? 48.0f : 2400.0f / extent;
  const auto T = render::MapTransform::plan(lo, hi, ppm);
  const auto renderer = render::makeRenderer(scene, {"embree", 0});
  const std::vector<StoreyPlan> plans = storeyPlans(*scene, *renderer, T);
  const float floor_z = plans.front().floor_z;
  nlohmann::json plan_files = nlohmann::json::array();
  for (const auto& p : plans)
    plan_files.push_back({{"file", p.file}, {"floor_z", p.floor_z}, {"cut_z", p.floor_z + 1.5f}});

  std::set<int> levels;
  nlohmann::json rooms = nlohmann::json::array();
  for (const auto& r : scene->regions) {
    levels.insert(r.level);
    rooms.push_back({{"name", r.name}, {"label", r.label}, {"level", r.level}, {"area", r.area()}});
  }
  nlohmann::json info = {{"format", "emnav-import"},
                         {"version", 1},
                         {"source", fs::absolute(o.src).string()},
                         {"up", o.up},
                         {"scale", o.scale},
                         {"triangles", scene->triangleCount()},
                         {"objects", scene->objects.size()},
                         {"rooms", rooms},
                         {"levels", std::max<std::size_t>(1, levels.size())},
                         {"footprint", {lo.x(), lo.y(), hi.x(), hi.y()}},
                         {"plan", {{"pixels_per_metre", ppm}, {"cut_z", floor_z + 1.5f}, {"storeys", plan_files}}},
                         {"graph_settings", sim::importedHouseGraphSettings()},
                         {"warnings", warnings}};
  if (!levels_info.is_null()) info["level_list"] = levels_info;
  if (!sh3d_info.is_null()) info["sweet_home_3d"] = sh3d_info;
  if (!segmentation.is_null()) info["segmentation"] = segmentation;
  info["room_types"] = room_types;
  const nlohmann::json entry = {{"name", name}, {"dir", name}, {"split", o.split}, {"source", info["source"]}};
  const fs::path houses_dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  nlohmann::json index = sim::mergeHousesIndex(houses_dir, {entry}, [](const nlohmann::json&) { return true; });
  index["count"] = index["houses"].size();

  fs::create_directories(houses_dir);
  AtomicPath dir(out);
  fs::create_directories(dir.tmp());
  assets::saveScene(*scene, dir.tmp() / "house.glb");
  writeJsonAtomic(dir.tmp() / "house.json", info);
  for (const auto& p : plans) render::writePngRGB(dir.tmp() / p.file, p.image);
  if (fs::exists(out, ec)) fs::remove_all(out);  // --force
  dir.commit();
  writeJsonAtomic(houses_dir / "houses.json", index);

  std::printf("imported %s -> %s: %zu triangles, %zu objects, %zu rooms on %zu level(s), split %s\n", o.src.c_str(),
              out.string().c_str(), scene->triangleCount(), scene->objects.size(), scene->regions.size(),
              std::max<std::size_t>(1, levels.size()), o.split.c_str());
  for (const auto& r : scene->regions)
    std::printf("  %-14s %-20s level %d  %.1f m2\n", r.label.c_str(), r.name.c_str(), r.level, r.area());
  for (const auto& l : segmentation_lines) std::printf("%s\n", l.c_str());
  for (const auto& l : typing_lines) std::printf("%s\n", l.c_str());
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

}  // namespace

void addImportCommand(CLI::App& app) {
  auto o = std::make_shared<ImportCmdOptions>();
  CLI::App* cmd = app.add_subcommand(
      "import",
      "Turn a mesh (any format assimp reads: IFC, OBJ, glTF, FBX, ...) or a Sweet Home 3D home (.sh3d, Home.xml) "
      "into a house folder that graph, "
      "gen-tasks, features, train and rollout take: DIR/NAME/{house.glb, house.json, plan.png} and "
      "DIR/houses.json");
  cmd->add_option("src", o->src, "the mesh file, .sh3d or Home.xml")->required();
  cmd->add_option("--out", o->out, "the house folder DIR/NAME (NAME becomes the scan name)")->required();
  cmd->add_option("--split", o->split, "the split the house joins in DIR/houses.json")
      ->check(CLI::IsMember({"train", "val_unseen", "test"}))
      ->capture_default_str();
  cmd->add_option("--up", o->up, "up axis of the file: auto (from the format), y or z")
      ->check(CLI::IsMember({"auto", "y", "z"}))
      ->capture_default_str();
  cmd->add_option("--scale", o->scale, "multiply positions (0.01 for centimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--regions", o->regions,
                  "rooms from a JSON file instead of the mesh's own naming: {\"regions\": [{\"label\": \"kitchen\", "
                  "\"name\": ..., \"floor_z\": ..., \"polygon\": [[x, y], ...]}, ...]} in emnav's frame (z up, "
                  "metres; the semantics sidecar's format)");
  cmd->add_option("--catalog", o->catalog,
                  "Sweet Home 3D: the jar whose models a bare Home.xml names (default: Debian's "
                  "/usr/share/sweethome3d/sweethome3d.jar)");
  cmd->add_flag("--segment-rooms", o->segment_rooms,
                "segment the rooms from the walkable floor (room_N, type unknown) even when the mesh or --regions "
                "names them, and print each withheld room's best IoU with a segment (what a mesh that names no "
                "rooms gets anyway)");
  cmd->add_flag("--withhold-room-names", o->withhold_room_names,
                "type every room by its contents alone (what a room that names nothing gets) and score it against "
                "the type its name gives");
  cmd->add_flag("--force", o->force, "replace an existing DIR/NAME");
  cmd->callback([o] { runImport(*o); });
}

}  // namespace emnav::tools
