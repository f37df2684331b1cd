// `emnav gen-houses`: procedural houses, each in its own folder (house.glb, its semantics
// sidecar with object colours, plan.png, house.json), and DIR/houses.json listing them with
// their split. House i of split s is named s_i (train_007) and seeded from (--seed, s, i) only,
// so that no house depends on how many houses any split has: asking for more houses of a split
// adds houses to it and moves or changes none (an experiment's test houses stay its test houses
// however many train houses it is given). The output is byte-identical for the same options.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "render/parallel.h"
#include "scenes/catalog_furniture.h"
#include "scenes/house_generator.h"
#include "scenes/house_lighting.h"
#include "scenes/layouts.h"
#include "sim/episodes/task_house_io.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>

namespace emnav::tools {
namespace {

namespace fs = std::filesystem;

struct GenHousesOptions {
  int count = 10;
  int train = -1, val_unseen = -1, test = -1;  // per split; -1: from --count and the fractions
  std::uint64_t seed = 1;
  std::string out;
  std::string generator = "classic";
  std::string furniture = "procedural";
  std::string walls = "saturated";
  std::string light = "flat";
  int floors = 1;
  int min_rooms = 5;
  int max_rooms = 12;
  double val_fraction = 0.15;
  double test_fraction = 0.15;
  int threads = 0;
};

constexpr const char* kSplits[] = {"train", "val_unseen", "test"};

// Houses per split: as given, or --count split by the fractions (at least one house in each
// held-out split once there are 3).
std::array<int, 3> splitCounts(const GenHousesOptions& o) {
  if (o.train >= 0 || o.val_unseen >= 0 || o.test >= 0)
    return {std::max(o.train, 0), std::max(o.val_unseen, 0), std::max(o.test, 0)};
  const int n = o.count;
  int n_val = int(std::lround(o.val_fraction * n)), n_test = int(std::lround(o.test_fraction * n));
  if (n >= 3) n_val = std::max(n_val, 1), n_test = std::max(n_test, 1);
  n_val = std::min(n_val, n), n_test = std::min(n_test, n - n_val);
  return {n - n_val - n_test, n_val, n_test};
}

// "train_007": at least 3 digits, more when the split has 1,000 houses or more.
std::string houseName(const std::string& split, int i, int count) {
  int digits = 3;
  for (int n = count - 1; n >= 1000; n /= 10) ++digits;
  std::string num = std::to_string(i);
  if (int(num.size()) < digits) num.insert(0, std::size_t(digits) - num.size(), '0');
  return split + "_" + num;
}

struct HouseJob {
  std::string split, name;
  int index = 0;
};

void run(const GenHousesOptions& o) {
  if (o.out.empty()) throw Error("--out", "an output folder is required");
  const bool per_split = o.train >= 0 || o.val_unseen >= 0 || o.test >= 0;
  if (!per_split && o.val_fraction + o.test_fraction >= 1.0)
    throw Error("--val-fraction/--test-fraction", "must sum to less than 1");
  if (o.generator == "classic" && (o.floors < 1 || o.floors > 2))
    throw CLI::ValidationError("--floors",
                               "the classic generator makes 1 or 2 floors, got " + std::to_string(o.floors));
  const fs::path out(o.out);
  fs::create_directories(out);
  scenes::HouseParams base;
  base.plan.min_rooms = o.min_rooms;
  base.plan.max_rooms = o.max_rooms;
  base.plan.floors = o.floors;
  base.plan.generator = o.generator;
  base.walls = o.walls;
  base.light = o.light;
  if (o.furniture == "catalog")  // once for every house: the models load once
    base.catalog = std::make_shared<const scenes::CatalogFurniture>(
        assets::loadFurnitureCatalog(assets::defaultFurnitureLibraries()));
  {  // Fail on bad parameters before any work starts.
    scenes::Rng probe(1);
    scenes::generateFloorPlan(base.plan, probe);
  }
  const std::array<int, 3> counts = splitCounts(o);
  std::vector<HouseJob> jobs;
  for (int s = 0; s < 3; ++s)
    for (int i = 0; i < counts[std::size_t(s)]; ++i)
      jobs.push_back({kSplits[s], houseName(kSplits[s], i, counts[s]), i});
  if (jobs.empty()) throw Error("--train/--val-unseen/--test", "no houses asked for");
  nlohmann::json config = {
      {"count", jobs.size()},     {"splits", {{"train", counts[0]}, {"val_unseen", counts[1]}, {"test", counts[2]}}},
      {"seed", o.seed},           {"floors", o.floors},
      {"min_rooms", o.min_rooms}, {"max_rooms", o.max_rooms}};
  if (o.generator != "classic") config["generator"] = o.generator;  // absent: classic, as before there were two
  if (o.furniture != "procedural") config["furniture"] = o.furniture;
  if (o.walls != "saturated") config["walls"] = o.walls;
  if (o.light != "flat") config["light"] = o.light;
  writeConfig(out, "gen-houses", config);
  std::vector<nlohmann::json> entries(jobs.size());
  Progress progress("gen-houses", jobs.size(), isatty(2));
  std::mutex mu;
  std::exception_ptr failure;
  render::parallelFor(jobs.size(), resolveThreads(o.threads), [&](std::size_t i, int) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (failure) return;
    }
    try {
      const HouseJob& job = jobs[i];
      scenes::HouseParams p = base;
      p.seed = scenes::houseSeed(o.seed, job.split, job.index);
      const scenes::House h = scenes::generateHouse(p);
      scenes::writeHouse(h, out / job.name);
      entries[i] = {{"name", job.name},
                    {"dir", job.name},
                    {"split", job.split},
                    {"seed", p.seed},
                    {"rooms", h.plan.rooms.size()},
                    {"area", h.plan.footprint.area()},
                    {"objects", h.scene.objects.size()},
                    {"triangles", h.scene.triangleCount()}};
      progress.tick();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!failure) failure = std::current_exception();
    }
  });
  progress.finish();
  if (failure) std::rethrow_exception(failure);
  // Houses imported into this folder (`emnav import`, their entries have a "source") stay;
  // earlier generated ones are replaced.
  nlohmann::json index =
      sim::mergeHousesIndex(out, entries, [](const nlohmann::json& house) { return house.contains("source"); });
  index["seed"] = o.seed;
  index["count"] = jobs.size();
  const nlohmann::json& splits = index["splits"];
  writeJsonAtomic(out / "houses.json", index);
  std::printf("wrote %zu houses to %s (train %zu, val_unseen %zu, test %zu)\n", jobs.size(), out.string().c_str(),
              splits["train"].size(), splits["val_unseen"].size(), splits["test"].size());
  std::printf("plan images: %s\n", (out / "*" / "plan.png").string().c_str());
  for (std::size_t i = 0; i < std::min<std::size_t>(jobs.size(), 3); ++i)
    std::printf("  %s\n", (out / jobs[i].name / "plan.png").string().c_str());
}

}  // namespace

void addGenHousesCommand(CLI::App& app) {
  auto o = std::make_shared<GenHousesOptions>();
  CLI::App* c = app.add_subcommand("gen-houses", "generate procedural houses with room and object semantics");
  auto* count = c->add_option("--count", o->count, "number of houses, split by --val-fraction and --test-fraction")
                    ->check(CLI::Range(1, 100000))
                    ->capture_default_str();
  auto* train = c->add_option("--train", o->train, "train houses (instead of --count and the fractions)")
                    ->check(CLI::Range(0, 100000));
  auto* val = c->add_option("--val-unseen", o->val_unseen, "val_unseen houses (with --train and --test)")
                  ->check(CLI::Range(0, 100000));
  auto* test =
      c->add_option("--test", o->test, "test houses (with --train and --val-unseen)")->check(CLI::Range(0, 100000));
  for (auto* split : {train, val, test}) split->excludes(count);
  c->add_option("--seed", o->seed, "random seed; house i of split s is seeded from (seed, s, i)")
      ->capture_default_str();
  c->add_option("--out", o->out, "output folder")->required();
  c->add_option("--generator", o->generator,
                "classic: a rectangle cut by a straight hallway (the first experiments'); homes: L, T and U "
                "footprints, open plans, corridors that turn, en-suites, terraces (scenes/home_layout.h)")
      ->check(CLI::IsMember(scenes::floorPlanGenerators()))
      ->capture_default_str();
  c->add_option("--furniture", o->furniture,
                "procedural: boxy furniture built from parts; catalog: models people made, from Sweet Home 3D's "
                "catalogs (sweethome3d, sweethome3d-furniture), where one of the item's category fits its size")
      ->check(CLI::IsMember({"procedural", "catalog"}))
      ->capture_default_str();
  c->add_option("--walls", o->walls,
                "wall paints: saturated (eleven colours, the earlier houses'), homes (mostly white and pale, as homes "
                "are painted) or textured (homes, with tiled bathrooms and some rooms papered; scenes/house_style.h)")
      ->check(CLI::IsMember(scenes::wallPaletteNames()))
      ->capture_default_str();
  c->add_option("--light", o->light,
                "flat (the renderers' headlight, the earlier houses') or homes (windows in the outside walls and a "
                "lamp on each ceiling, daylight and lamps drawn per house, baked into the mesh with soft shadows and "
                "ambient occlusion; scenes/house_lighting.h)")
      ->check(CLI::IsMember(scenes::lightNames()))
      ->capture_default_str();
  c->add_option("--floors", o->floors,
                "floors per house (classic 1 or 2: a walled stair in the hallway strip; each floor has 4..7 rooms "
                "within --min/--max-rooms besides its hallways and the stairs; homes: 1 to 3, 0 drawn per house: one "
                "in 55 %, two in 33 %, three in 12 %)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  c->add_option("--min-rooms", o->min_rooms, "fewest rooms per house")->check(CLI::Range(1, 12))->capture_default_str();
  c->add_option("--max-rooms", o->max_rooms, "most rooms per house")->check(CLI::Range(1, 12))->capture_default_str();
  auto* val_f = c->add_option("--val-fraction", o->val_fraction, "with --count: share of houses in val_unseen")
                    ->check(CLI::Range(0.0, 1.0))
                    ->capture_default_str();
  auto* test_f = c->add_option("--test-fraction", o->test_fraction, "with --count: share of houses in test")
                     ->check(CLI::Range(0.0, 1.0))
                     ->capture_default_str();
  for (auto* split : {train, val, test}) split->excludes(val_f)->excludes(test_f);
  c->add_option("--threads", o->threads, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->callback([o] { run(*o); });
}

}  // namespace emnav::tools
