// End to end on two real homes nobody here made (Sweet Home 3D's Studio and 2-bedroom
// apartment, from Debian's sweethome3d jar): import -> graph -> gen-tasks -> features -> a few
// training iterations -> rollout, all through the CLI, as a user with their own homes would.
#include "assets/core/atomic_file.h"
#include "assets/sweethome_scene.h"
#include "assets/zip_archive.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST(ImportedHomes, ImportGraphTasksFeaturesTrainRollout) {
  const fs::path jar = assets::defaultSweetHomeCatalog();
  if (jar.empty())
    GTEST_SKIP() << "Debian's sweethome3d package is not installed (/usr/share/sweethome3d/sweethome3d.jar); "
                    "tools/install-deps.sh --test installs it";
  const fs::path dir = testkit::scratchDir("imported_homes_e2e");
  const fs::path houses = dir / "houses", graphs = dir / "graphs", tasks = dir / "tasks", features = dir / "features",
                 run = dir / "run", roll = dir / "rollout";
  assets::ZipArchive zip(jar);
  const std::pair<const char*, const char*> homes[] = {{"Studio", "train"}, {"2BedroomApartment", "val_unseen"}};
  for (const auto& [name, split] : homes) {
    const fs::path xml = dir / (std::string(name) + ".xml");
    std::ofstream(xml) << zip.read("com/eteks/sweethome3d/io/resources/examples/" + std::string(name) + ".xml");
    auto r = testkit::runEmnav("import " + q(xml) + " --out " + q(houses / name) + " --split " + split, dir / "log");
    ASSERT_EQ(r.code, 0) << r.err;
    r = testkit::runEmnav("graph --scene " + q(houses / name / "house.glb") + " --out " + q(graphs) + " --no-image",
                          dir / "log");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string(name) + ":"), std::string::npos) << r.out;  // scan name = folder name
  }
  auto r = testkit::runEmnav("gen-tasks --houses " + q(houses) + " --graphs " + q(graphs) + " --out " + q(tasks) +
                                 " --vln-per-house 6 --ndh-per-house 2",
                             dir / "log");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json train = readJson(tasks / "R2R_train.json"), val = readJson(tasks / "R2R_val_unseen.json");
  ASSERT_FALSE(train.empty());
  ASSERT_FALSE(val.empty());
  EXPECT_EQ(train[0]["scan"], "Studio");
  EXPECT_EQ(val[0]["scan"], "2BedroomApartment");
  bool names_a_room = false;  // the homes' own rooms, typed from their names
  for (const auto& e : val)
    for (const auto& i : e["instructions"])
      for (const char* room : {"bathroom", "kitchen", "bedroom", "living room", "hallway"})
        names_a_room |= i.get<std::string>().find(room) != std::string::npos;
  EXPECT_TRUE(names_a_room);

  r = testkit::runEmnav("features --no-progress --houses " + q(houses) + " --graphs " + q(tasks / "graphs") +
                            " --out " + q(features) +
                            " --width 32 --height 24 --epochs 1 --views-per-node 2 --threads 2",
                        dir / "log");
  ASSERT_EQ(r.code, 0) << r.err;
  r = testkit::runEmnav("train --houses " + q(houses) + " --tasks " + q(tasks) + " --features " +
                            q(features / "features.bin") + " --out " + q(run) +
                            " --iterations 4 --batch-size 4 --eval-every 2 --eval-splits val_unseen --threads 1",
                        dir / "log");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(run / "checkpoints" / "best_vln.pt"));
  r = testkit::runEmnav("rollout --houses " + q(houses) + " --tasks " + q(tasks / "R2R_val_unseen.json") + " --run " +
                            q(run) + " --episodes 2 --size 32x24 --map-size 64 --no-gif --threads 1 --out " + q(roll),
                        dir / "log");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json m = readJson(roll / "metrics.json");
  ASSERT_EQ(m["per_episode"].size(), 2u);
  for (const auto& e : m["per_episode"]) {
    EXPECT_GT(e["pl"].get<double>(), -1e-9);
    EXPECT_GE(e["ne"].get<double>(), 0.0);
  }
  fs::remove_all(dir);
}
