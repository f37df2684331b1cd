#include "tools/data_stages.h"

#include <cstdio>
#include <string>

namespace emnav::tools {
namespace {

std::string fraction(int part, int total) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9f", double(part) / double(total));
  return buf;
}

}  // namespace

nlohmann::json genHousesArgs(const HouseCounts& n, std::uint64_t seed, const std::filesystem::path& out, int threads) {
  // Flag and value pairs, one pair a line.
  // clang-format off
  return {"gen-houses",
          "--count", std::to_string(n.total()),
          "--seed", std::to_string(seed),
          "--out", out.string(),
          "--val-fraction", fraction(n.val_unseen, n.total()),
          "--test-fraction", fraction(n.test, n.total()),
          "--threads", std::to_string(threads)};
  // clang-format on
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
