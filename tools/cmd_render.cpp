// `emnav render`: R2R-style 36-view panoramas (RGB, depth, semantics) of a mesh, off-screen.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "assets/importer.h"
#include "render/backend_choice.h"
#include "render/contact_sheet.h"
#include "render/image_io.h"
#include "render/output_list.h"
#include "render/panorama.h"
#include "render/ray_tracer.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace emnav::tools {
namespace {
namespace fs = std::filesystem;

constexpr const char* kRenderHelp =
    R"(Renders 36-view panoramas (MatterSim / R2R conventions: viewIndex = 12 * elevationIndex +
headingIndex, elevations -30, 0, +30 degrees, headings 0..330 clockwise from +y) at one
position (--position) or at every line of a file (--positions).

Output, per position i, in OUT/pano_NNNN/ (each folder appears complete or not at all):
  rgb/view_VV.png        8-bit RGB, VV = view index 00..35
  depth/view_VV.png      16-bit grey, z-depth in 0.25 mm units (value / 4000 = metres), 0 = none
  semantic/view_VV.png   object ids colour-coded (stable colour per id, 0 black)
  semantic/object_VV.png, category_VV.png, region_VV.png
                         raw 16-bit ids: object id (0 none), category id (0 unknown),
                         region index + 1 (0 outside every room)
  contact_sheet.png      12 x 3 grid of the RGB views: headings 0..330 left to right, top row
                         looks up (+30), middle the horizon, bottom down (-30); also
                         contact_sheet_depth.png / contact_sheet_semantic.png for those outputs
  equirect_rgb.png, equirect_depth.png (range, not z-depth), equirect_semantic.png
                         with --equirect (Embree only): 360 x 180 degrees, heading 0 at the
                         centre column, up at the top
With a heading (--heading, or a 4th number on a --positions line) the position renders one
view at that heading and --elevation instead: rgb.png, depth.png, semantic.png, object.png, ...
OUT/config.json records the options, OUT/poses.json each folder's pose, OUT/semantics.json the
object, category and region names behind the ids.)";

struct RenderConfig {
  std::string scene;
  std::string position;
  std::string positions_file;
  double heading = NAN;  // degrees; set -> single view
  double elevation = 0.0;
  std::string size = "640x480";
  double vfov = 60.0;
  std::string out = "render_out";
  std::string outputs = "rgb,depth,semantic";
  bool equirect = false;
  std::string equirect_size = "2048x1024";
  std::string up = "auto";
  float scale = 1.0f;
  int threads = 0;
  std::string renderer = "auto";
  bool labels = false;
};

struct Pose {
  render::Vec3 position;
  bool has_heading = false;
  float heading_deg = 0.0f;
};

std::vector<Pose> readPositions(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file, "cannot read the positions file");
  std::vector<Pose> poses;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::stringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(tok, &used));
        if (used != tok.size() || !std::isfinite(v.back())) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        throw Error(file + ":" + std::to_string(lineno),
                    "'" + tok + "' is not a finite number (expected 'x y z [heading_deg]')");
      }
    }
    if (v.empty()) continue;
    if (v.size() != 3 && v.size() != 4)
      throw Error(file + ":" + std::to_string(lineno),
                  "expected 'x y z [heading_deg]', got " + std::to_string(v.size()) + " numbers");
    Pose p;
    p.position = render::Vec3(float(v[0]), float(v[1]), float(v[2]));
    if (v.size() == 4) p.has_heading = true, p.heading_deg = float(v[3]);
    poses.push_back(p);
  }
  if (poses.empty()) throw Error(file, "no positions (one 'x y z [heading_deg]' per line)");
  return poses;
}

render::ImageI regionPlusOne(const render::ImageI& region) {
  render::ImageI r = region;
  for (auto& v : r.data) v += 1;
  return r;
}

// Writes one frame's images: DIR/<folder>/<name>_<stem>.png in a panorama, DIR/<folder or
// name>.png for a single view (stem empty).
void writeFrame(const render::Frame& f, const fs::path& dir, const std::string& stem, unsigned outputs) {
  auto file = [&](const std::string& folder, const std::string& name) {
    if (!stem.empty()) return dir / folder / (name + "_" + stem + ".png");
    return dir / ((name == "view" ? folder : name) + ".png");
  };
  if (outputs & render::kRGB) render::writePngRGB(file("rgb", "view"), f.rgb);
  if (outputs & render::kDepth) render::writeDepthPng(file("depth", "view"), f.depth);
  if (outputs & render::kSemantic) {
    render::writeSemanticPng(file("semantic", "view"), f.object);
    render::writeIdPng16(file("semantic", "object"), f.object);
    render::writeIdPng16(file("semantic", "category"), f.category);
    render::writeIdPng16(file("semantic", "region"), regionPlusOne(f.region));
  }
}

nlohmann::json semanticsIndex(const assets::Scene& s) {
  nlohmann::json objects = nlohmann::json::array(), regions = nlohmann::json::array();
  for (const auto& o : s.objects)
    objects.push_back({{"id", o.id}, {"name", o.name}, {"category", o.category}, {"region", o.region}});
  for (const auto& r : s.regions)
    regions.push_back({{"id", r.id}, {"png_value", r.id + 1}, {"name", r.name}, {"label", r.label}});
  return {{"categories", s.categories}, {"objects", objects}, {"regions", regions}};
}

void runRender(const RenderConfig& cfg) {
  // Everything is checked before anything is written.
  if (cfg.position.empty() == cfg.positions_file.empty())
    throw Error("emnav render", "give exactly one of --position x,y,z or --positions FILE");
  std::vector<Pose> poses;
  if (!cfg.position.empty()) {
    Pose p;
    p.position = parseVec3("--position", cfg.position);
    if (std::isfinite(cfg.heading)) p.has_heading = true, p.heading_deg = float(cfg.heading);
    poses.push_back(p);
  } else {
    poses = readPositions(cfg.positions_file);
  }
  const auto [w, h] = parseSize("--size", cfg.size);
  if (!(cfg.vfov > 1.0 && cfg.vfov < 179.0))
    throw Error("--vfov", "expected degrees in (1, 179), got " + std::to_string(cfg.vfov));
  if (!std::isfinite(cfg.elevation) || std::abs(cfg.elevation) > 90.0)
    throw Error("--elevation", "expected degrees in [-90, 90]");
  const unsigned outputs = render::parseOutputs(cfg.outputs, "--outputs");
  const auto [ew, eh] = parseSize("--equirect-size", cfg.equirect_size);
  if (cfg.equirect && cfg.renderer == "osmesa") throw Error("--equirect", "needs the embree renderer");
  if (!(cfg.scale > 0.0f) || !std::isfinite(cfg.scale)) throw Error("--scale", "expected a positive number");
  if (!fs::exists(cfg.scene)) throw Error(cfg.scene, "no such file");

  assets::ImportOptions io;
  io.up = cfg.up;
  io.scale = cfg.scale;
  auto scene = std::make_shared<const assets::Scene>(assets::loadScene(cfg.scene, io));
  render::RendererConfig rc;
  rc.backend = cfg.equirect ? "embree" : render::resolveBackend(cfg.renderer, w, h);
  rc.threads = resolveThreads(cfg.threads);
  auto renderer = render::makeRenderer(scene, rc);
  const render::Intrinsics k{w, h, float(cfg.vfov * M_PI / 180.0)};
  render::RenderOptions opt;
  opt.outputs = outputs;

  const fs::path out(cfg.out);
  fs::create_directories(out);
  writeConfig(out, "render",
              {{"scene", cfg.scene},
               {"position", cfg.position},
               {"positions", cfg.positions_file},
               {"heading", std::isfinite(cfg.heading) ? nlohmann::json(cfg.heading) : nlohmann::json()},
               {"elevation", cfg.elevation},
               {"size", cfg.size},
               {"vfov", cfg.vfov},
               {"out", cfg.out},
               {"outputs", cfg.outputs},
               {"equirect", cfg.equirect},
               {"equirect_size", cfg.equirect_size},
               {"up", cfg.up},
               {"scale", cfg.scale},
               {"threads", rc.threads},
               {"renderer", rc.backend},
               {"labels", cfg.labels},
               {"triangles", scene->triangleCount()}});
  writeJsonAtomic(out / "semantics.json", semanticsIndex(*scene));

  nlohmann::json index = nlohmann::json::array();
  Progress progress("render", poses.size(), poses.size() > 1);
  std::vector<render::Frame> views;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "pano_%04zu", i);
    const Pose& p = poses[i];
    AtomicPath dir(out / name);
    fs::create_directories(dir.tmp());
    if (p.has_heading) {
      render::Frame f;
      renderer->render({p.position, float(p.heading_deg * M_PI / 180.0), float(cfg.elevation * M_PI / 180.0)}, k, opt,
                       f);
      writeFrame(f, dir.tmp(), "", outputs);
    } else {
      renderer->renderViews(render::panoramaPoses(p.position), k, opt, views);
      for (const char* sub : {"rgb", "depth", "semantic"}) {
        const unsigned bit = sub[0] == 'r' ? render::kRGB : sub[0] == 'd' ? render::kDepth : render::kSemantic;
        if (outputs & bit) fs::create_directories(dir.tmp() / sub);
      }
      for (int v = 0; v < render::kViews; ++v) {
        char stem[8];
        std::snprintf(stem, sizeof stem, "%02d", v);
        writeFrame(views[std::size_t(v)], dir.tmp(), stem, outputs);
      }
      auto sheet = [&](auto image_of) {
        std::vector<render::ImageRGB> imgs;
        for (const auto& f : views) imgs.push_back(image_of(f));
        std::vector<const render::ImageRGB*> ptrs;
        for (const auto& im : imgs) ptrs.push_back(&im);
        return render::contactSheet(ptrs, 2, cfg.labels);
      };
      if (outputs & render::kRGB) {
        std::vector<const render::ImageRGB*> ptrs;
        for (const auto& f : views) ptrs.push_back(&f.rgb);
        render::writePngRGB(dir.tmp() / "contact_sheet.png", render::contactSheet(ptrs, 2, cfg.labels));
      }
      if (outputs & render::kDepth)
        render::writePngRGB(dir.tmp() / "contact_sheet_depth.png",
                            sheet([](const render::Frame& f) { return render::depthToRgb(f.depth); }));
      if (outputs & render::kSemantic)
        render::writePngRGB(dir.tmp() / "contact_sheet_semantic.png",
                            sheet([](const render::Frame& f) { return render::colorizeIds(f.object); }));
    }
    if (cfg.equirect) {
      const render::Frame e = render::renderEquirect(*renderer, p.position, ew, eh, opt);
      if (outputs & render::kRGB) render::writePngRGB(dir.tmp() / "equirect_rgb.png", e.rgb);
      if (outputs & render::kDepth) render::writeDepthPng(dir.tmp() / "equirect_depth.png", e.depth);
      if (outputs & render::kSemantic) render::writeSemanticPng(dir.tmp() / "equirect_semantic.png", e.object);
    }
    dir.commit();
    nlohmann::json entry{{"folder", name}, {"position", {p.position.x(), p.position.y(), p.position.z()}}};
    if (p.has_heading) entry["heading_deg"] = p.heading_deg, entry["elevation_deg"] = cfg.elevation;
    index.push_back(entry);
    progress.tick();
  }
  progress.finish();
  writeJsonAtomic(out / "poses.json", index);
  std::printf("rendered %zu %s of %s (%zu triangles) into %s\n", poses.size(),
              poses.size() == 1 ? "position" : "positions", cfg.scene.c_str(), scene->triangleCount(), cfg.out.c_str());
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto cfg = std::make_shared<RenderConfig>();
  CLI::App* c = app.add_subcommand("render", "Render 36-view panoramas (RGB, depth, semantics) of a mesh");
  c->footer(kRenderHelp);
  c->add_option("--scene", cfg->scene, "mesh file (any format assimp reads, + FILE.semantics.json)")->required();
  c->add_option("--position", cfg->position, "camera position x,y,z in metres (emnav frame, z up)");
  c->add_option("--positions", cfg->positions_file, "file with one 'x y z [heading_deg]' per line (# comments)");
  c->add_option("--heading", cfg->heading, "degrees clockwise from +y: render one view instead of a panorama");
  c->add_option("--elevation", cfg->elevation, "degrees up, for single views")->capture_default_str();
  c->add_option("--size", cfg->size, "per-view size WxH")->capture_default_str();
  c->add_option("--vfov", cfg->vfov, "vertical field of view in degrees")->capture_default_str();
  c->add_option("--out", cfg->out, "output folder")->capture_default_str();
  c->add_option("--outputs", cfg->outputs, "comma-separated subset of rgb,depth,semantic")->capture_default_str();
  c->add_flag("--equirect", cfg->equirect, "also trace an equirectangular panorama (Embree)");
  c->add_option("--equirect-size", cfg->equirect_size, "equirectangular size WxH")->capture_default_str();
  c->add_option("--up", cfg->up, "up axis of the file: auto (from the format), y or z")
      ->check(CLI::IsMember({"auto", "y", "z"}))
      ->capture_default_str();
  c->add_option("--scale", cfg->scale, "multiplies positions after the axis change (0.01 for cm)")
      ->capture_default_str();
  c->add_option("--threads", cfg->threads, "threads (0 = all cores)")->capture_default_str();
  c->add_option("--renderer", cfg->renderer, "backend: embree, osmesa or " + render::autoBackendHelp())
      ->check(CLI::IsMember({"auto", "embree", "osmesa"}))
      ->capture_default_str();
  c->add_flag("--labels", cfg->labels, "print view indices on the contact sheets");
  c->callback([cfg] { runRender(*cfg); });
}

}  // namespace emnav::tools
