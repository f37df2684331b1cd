// `emnav gen-houses`: N procedural houses, each in its own folder (house.glb, its semantics
// sidecar with object colours, plan.png, house.json), and DIR/houses.json listing them with a
// train / val_unseen / test split. House i is seeded from (--seed, i) only, so a house does
// not depend on --count; the output is byte-identical for the same options.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "assets/core/progress.h"
#include "render/parallel.h"
#include "scenes/house_generator.h"
#include "sim/episodes/task_house_io.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

#include <unistd.h>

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
  std::uint64_t seed = 1;
  std::string out;
  int floors = 1;
  int min_rooms = 5;
  int max_rooms = 12;
  double val_fraction = 0.15;
  double test_fraction = 0.15;
  int threads = 0;
};

std::string houseName(int i, int count) {
  int digits = 3;
  for (int n = count - 1; n >= 1000; n /= 10) ++digits;
  std::string num = std::to_string(i);
  if (int(num.size()) < digits) num.insert(0, std::size_t(digits) - num.size(), '0');
  return "house_" + num;
}

// Shuffled by the seed; at least one house in each held-out split once there are 3.
std::vector<std::string> makeSplit(int n, double val_f, double test_f, std::uint64_t seed) {
  int n_val = int(std::lround(val_f * n)), n_test = int(std::lround(test_f * n));
  if (n >= 3) n_val = std::max(n_val, 1), n_test = std::max(n_test, 1);
  n_val = std::min(n_val, n), n_test = std::min(n_test, n - n_val);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[std::size_t(i)] = i;
  scenes::Rng rng(scenes::Rng::mix(seed ^ 0x5EED5EED5EEDull));
  rng.shuffle(order);
  std::vector<std::string> split(static_cast<std::size_t>(n), "train");
  for (int k = 0; k < n_test; ++k) split[std::size_t(order[std::size_t(k)])] = "test";
  for (int k = n_test; k < n_test + n_val; ++k) split[std::size_t(order[std::size_t(k)])] = "val_unseen";
  return split;
}

void run(const GenHousesOptions& o) {
  if (o.out.empty()) throw Error("--out", "an output folder is required");
  if (o.val_fraction + o.test_fraction >= 1.0) throw Error("--val-fraction/--test-fraction", "must sum to less than 1");
  const fs::path out(o.out);
  fs::create_directories(out);
  scenes::HouseParams base;
  base.plan.min_rooms = o.min_rooms;
  base.plan.max_rooms = o.max_rooms;
  base.plan.floors = o.floors;
  {  // Fail on bad parameters before any work starts.
    scenes::Rng probe(1);
    scenes::generateFloorPlan(base.plan, probe);
  }
  writeConfig(out, "gen-houses",
              {{"count", o.count},
               {"seed", o.seed},
               {"floors", o.floors},
               {"min_rooms", o.min_rooms},
               {"max_rooms", o.max_rooms},
               {"val_fraction", o.val_fraction},
               {"test_fraction", o.test_fraction}});
  const auto split = makeSplit(o.count, o.val_fraction, o.test_fraction, o.seed);
  std::vector<nlohmann::json> entries(static_cast<std::size_t>(o.count));
  Progress progress("gen-houses", std::size_t(o.count), isatty(2));
  std::mutex mu;
  std::exception_ptr failure;
  render::parallelFor(std::size_t(o.count), resolveThreads(o.threads), [&](std::size_t i, int) {
    {
      std::lock_guard<std::mutex> lock(mu);
      if (failure) return;
    }
    try {
      scenes::HouseParams p = base;
      p.seed = scenes::houseSeed(o.seed, int(i));
      const scenes::House h = scenes::generateHouse(p);
      const std::string name = houseName(int(i), o.count);
      scenes::writeHouse(h, out / name);
      entries[i] = {{"name", name},
                    {"dir", name},
                    {"split", split[i]},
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
  index["count"] = o.count;
  const nlohmann::json& splits = index["splits"];
  writeJsonAtomic(out / "houses.json", index);
  std::printf("wrote %d houses to %s (train %zu, val_unseen %zu, test %zu)\n", o.count, out.string().c_str(),
              splits["train"].size(), splits["val_unseen"].size(), splits["test"].size());
  std::printf("plan images: %s\n", (out / "house_*" / "plan.png").string().c_str());
  for (int i = 0; i < std::min(o.count, 3); ++i)
    std::printf("  %s\n", (out / houseName(i, o.count) / "plan.png").string().c_str());
}

}  // namespace

void addGenHousesCommand(CLI::App& app) {
  auto o = std::make_shared<GenHousesOptions>();
  CLI::App* c = app.add_subcommand("gen-houses", "generate procedural houses with room and object semantics");
  c->add_option("--count", o->count, "number of houses")->check(CLI::Range(1, 100000))->capture_default_str();
  c->add_option("--seed", o->seed, "random seed; house i is seeded from (seed, i)")->capture_default_str();
  c->add_option("--out", o->out, "output folder")->required();
  c->add_option("--floors", o->floors,
                "floors per house (2: a walled stair in the hallway strip; each floor has 4..7 rooms within "
                "--min/--max-rooms besides its hallways and the stairs)")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  c->add_option("--min-rooms", o->min_rooms, "fewest rooms per house")->check(CLI::Range(1, 12))->capture_default_str();
  c->add_option("--max-rooms", o->max_rooms, "most rooms per house")->check(CLI::Range(1, 12))->capture_default_str();
  c->add_option("--val-fraction", o->val_fraction, "share of houses in val_unseen")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--test-fraction", o->test_fraction, "share of houses in test")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  c->add_option("--threads", o->threads, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->callback([o] { run(*o); });
}

}  // namespace emnav::tools
