// `emnav relight --houses IN --out OUT`: every house of IN (a houses.json folder, e.g. what
// `emnav import` wrote) with light baked in: daylight through its windows and a lamp in each
// room (render/scene_lights.h), soft shadows and ambient occlusion (render/light_bake.h), large
// triangles subdivided to carry it. OUT/NAME keeps IN/NAME's other files; OUT/houses.json is
// IN's. Render or compute features from OUT with the graphs of IN: the walkable geometry is the
// same (graphs built from OUT itself are drawn anew: the roadmap follows the triangulation).
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "assets/exporter.h"
#include "assets/importer.h"
#include "assets/mesh_subdivide.h"
#include "render/parallel.h"
#include "render/scene_lights.h"
#include "sim/episodes/task_house_io.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <mutex>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct RelightOptions {
  std::string houses, out;
  float max_edge = 0.5f;
  int threads = 0;
};

void relightHouse(const fs::path& in, const fs::path& out, float max_edge) {
  assets::Scene s = assets::loadScene(in / "house.glb");
  if (!s.light.empty()) throw Error((in / "house.glb").string(), "already has baked light");
  const render::LightRig rig = render::sceneLights(s);
  assets::subdivideTriangles(s, max_edge, std::vector<bool>(s.triangles.size(), true));
  render::bakeLight(s, rig);
  AtomicPath dir(out);
  fs::create_directories(dir.tmp());
  for (const auto& e : fs::directory_iterator(in)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != "house.glb" && name != "house.glb.semantics.json")
      fs::copy_file(e.path(), dir.tmp() / name, fs::copy_options::overwrite_existing);
  }
  assets::saveScene(s, dir.tmp() / "house.glb");
  dir.commit();
}

void runRelight(const RelightOptions& o) {
  const fs::path in(o.houses), out(o.out);
  if (fs::weakly_canonical(in) == fs::weakly_canonical(out))
    throw Error("--out", "must differ from --houses (the houses are written anew)");
  const std::vector<sim::HouseRef> refs = sim::listHouses(in);
  fs::create_directories(out);
  Progress bar("relight", refs.size(), isatty(2));
  std::mutex mu;
  std::exception_ptr failure;
  render::parallelFor(refs.size(), resolveThreads(o.threads), [&](std::size_t i, int) {
    try {
      // HouseRef::dir is IN/<dir>: the same place under OUT.
      relightHouse(refs[i].dir, out / fs::relative(refs[i].dir, in), o.max_edge);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure) failure = std::current_exception();
    }
    bar.tick();
  });
  bar.finish();
  if (failure) std::rethrow_exception(failure);
  if (fs::exists(in / "houses.json"))
    fs::copy_file(in / "houses.json", out / "houses.json", fs::copy_options::overwrite_existing);
  std::printf("relit %zu houses into %s\n", refs.size(), out.c_str());
}

}  // namespace

void addRelightCommand(CLI::App& app) {
  auto o = std::make_shared<RelightOptions>();
  CLI::App* c = app.add_subcommand(
      "relight",
      "Bake light into houses that have none (imported homes): daylight through their windows and a lamp in each "
      "room, with soft shadows and ambient occlusion; OUT is IN with every house.glb relit");
  c->add_option("--houses", o->houses, "folder of houses (houses.json), e.g. `emnav import`'s")->required();
  c->add_option("--out", o->out, "output folder")->required();
  c->add_option("--max-edge", o->max_edge, "triangles are split until no edge is longer (metres)")
      ->check(CLI::Range(0.1f, 10.0f))
      ->capture_default_str();
  c->add_option("--threads", o->threads, "houses in parallel (0 = all cores)")->capture_default_str();
  c->callback([o] { runRelight(*o); });
}

}  // namespace emnav::tools
