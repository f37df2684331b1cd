// `emnav info FILE`: what a mesh holds once imported (triangles, materials, textures,
// objects by category, regions, bounds in metres) and the warnings the importer raised.
#include "assets/importer.h"
#include "assets/scene.h"
#include "tools/commands.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <map>

namespace emnav::tools {
namespace {

struct InfoOptions {
  std::string file;
  std::string up = "auto";
  float scale = 1.0f;
  bool json = false;
  bool no_sidecar = false;
};

nlohmann::json describe(const assets::Scene& s, const std::vector<std::string>& warnings) {
  using nlohmann::json;
  json j;
  j["file"] = s.source;
  j["triangles"] = s.triangleCount();
  j["vertices"] = s.positions.size();
  int textured = 0;
  for (const auto& m : s.materials) textured += m.texture >= 0;
  j["materials"] = s.materials.size();
  j["textured_materials"] = textured;
  json tex = json::array();
  for (const auto& t : s.textures) tex.push_back({{"source", t.source}, {"width", t.width}, {"height", t.height}});
  j["textures"] = tex;
  std::map<std::string, int> per_cat;
  for (const auto& o : s.objects) per_cat[s.categories.at(std::size_t(o.category))]++;
  j["objects"] = s.objects.size();
  j["categories"] = per_cat;
  json regions = json::array();
  for (const auto& r : s.regions)
    regions.push_back({{"id", r.id},
                       {"label", r.label},
                       {"name", r.name},
                       {"level", r.level},
                       {"floor_z", r.floor_z},
                       {"area", r.area()}});
  j["regions"] = regions;
  const assets::Aabb b = s.bounds();
  j["bounds"] = {{"min", {b.min.x(), b.min.y(), b.min.z()}},
                 {"max", {b.max.x(), b.max.y(), b.max.z()}},
                 {"size", {b.size().x(), b.size().y(), b.size().z()}}};
  j["warnings"] = warnings;
  return j;
}

void printText(const assets::Scene& s, const nlohmann::json& j) {
  std::printf("%s\n", s.source.c_str());
  std::printf("  triangles  %zu\n  vertices   %zu\n", s.triangleCount(), s.positions.size());
  std::printf("  materials  %zu (%d textured)\n", s.materials.size(), j["textured_materials"].get<int>());
  std::printf("  textures   %zu", s.textures.size());
  for (const auto& t : s.textures) std::printf("  %s %dx%d", t.source.c_str(), t.width, t.height);
  std::printf("\n  objects    %zu", s.objects.size());
  const char* sep = ": ";
  for (const auto& [cat, n] : j["categories"].items()) {
    std::printf("%s%s %d", sep, cat.c_str(), n.get<int>());
    sep = ", ";
  }
  std::printf("\n  regions    %zu\n", s.regions.size());
  for (const auto& r : s.regions)
    std::printf("    %-3d %-14s %-18s level %d  floor %.2f m  area %.1f m2\n", r.id, r.label.c_str(), r.name.c_str(),
                r.level, r.floor_z, r.area());
  const assets::Aabb b = s.bounds();
  std::printf("  bounds     [%.2f, %.2f, %.2f] .. [%.2f, %.2f, %.2f] m  (%.2f x %.2f x %.2f m)\n", b.min.x(), b.min.y(),
              b.min.z(), b.max.x(), b.max.y(), b.max.z(), b.size().x(), b.size().y(), b.size().z());
  const auto& w = j["warnings"];
  std::printf("  warnings   %zu\n", w.size());
  for (const auto& x : w) std::printf("    %s\n", x.get<std::string>().c_str());
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info",
                                     "Import a mesh and describe it: triangles, materials, textures, "
                                     "objects, regions, bounding box in metres, warnings");
  cmd->add_option("file", opt->file, "mesh file (any format assimp reads; its .semantics.json is read too)")
      ->required();
  cmd->add_option("--up", opt->up, "up axis of the file: auto (from the format), y or z")
      ->check(CLI::IsMember({"auto", "y", "z"}))
      ->capture_default_str();
  cmd->add_option("--scale", opt->scale, "multiply positions (e.g. 0.01 for a mesh in centimetres)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", opt->json, "print JSON instead of text");
  cmd->add_flag("--no-sidecar", opt->no_sidecar, "ignore FILE.semantics.json");
  cmd->callback([opt] {
    assets::ImportOptions io;
    io.up = opt->up;
    io.scale = opt->scale;
    io.load_sidecar = !opt->no_sidecar;
    io.log_warnings = false;  // reported below
    std::vector<std::string> warnings;
    const assets::Scene s = assets::loadScene(opt->file, io, &warnings);
    const nlohmann::json j = describe(s, warnings);
    if (opt->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      printText(s, j);
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
  });
}

}  // namespace emnav::tools
