#include "tools/data_stages.h"

#include <string>

namespace emnav::tools {

nlohmann::json genHousesArgs(const HouseCounts& n, std::uint64_t seed, const std::filesystem::path& out, int threads) {
  // Flag and value pairs, one pair a line.
  // clang-format off
  nlohmann::json args = {"gen-houses",
                         "--train", std::to_string(n.train),
                         "--val-unseen", std::to_string(n.val_unseen),
                         "--test", std::to_string(n.test),
                         "--seed", std::to_string(seed),
                         "--out", out.string(),
                         "--threads", std::to_string(threads)};
  // clang-format on
  // The classic generator's stage is as it was before there were two (its stage log reused).
  if (n.generator != "classic")
    for (const char* a : {"--generator", n.generator.c_str(), "--floors", "0"}) args.push_back(a);
  if (n.furniture != "procedural")
    for (const char* a : {"--furniture", n.furniture.c_str()}) args.push_back(a);
  if (n.walls != "saturated")
    for (const char* a : {"--walls", n.walls.c_str()}) args.push_back(a);
  if (n.light != "flat")
    for (const char* a : {"--light", n.light.c_str()}) args.push_back(a);
  return args;
}

nlohmann::json genTasksArgs(const std::filesystem::path& houses, const std::filesystem::path& out, std::uint64_t seed,
                            int vln_per_house, int ndh_per_house, int threads) {
  // clang-format off
  return {"gen-tasks",
          "--houses", houses.string(),
          "--out", out.string(),
          "--seed", std::to_string(seed),
          "--vln-per-house", std::to_string(vln_per_house),
          "--ndh-per-house", std::to_string(ndh_per_house),
          "--threads", std::to_string(threads)};
  // clang-format on
}

}  // namespace emnav::tools
