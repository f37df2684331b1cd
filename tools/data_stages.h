// The generated data `emnav demo` and `emnav experiment` both start from: the argument lists of
// their gen-houses and gen-tasks stages (stage_log.h runs and reuses them). One definition, so
// that the demo with the experiment's sizes and seed makes the experiment's very houses.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace emnav::tools {

struct HouseCounts {
  int train = 60, val_unseen = 20, test = 30;
  // The floor-plan generator (scenes/layouts.h): "homes" (laid out like real homes, storeys
  // drawn per house; the default since 2026-12-25) or "classic" (every result before it).
  std::string generator = "homes";
  // "procedural" or "catalog" (`gen-houses --furniture`: models people made, where one fits).
  std::string furniture = "procedural";
  std::string walls = "saturated";  // `gen-houses --walls`
  std::string light = "flat";       // `gen-houses --light`
  int total() const { return train + val_unseen + test; }
};

// `gen-houses` making exactly these counts: house i of split s seeded from (seed, s, i), so that
// more houses of one split add to it and leave every other house as it was.
nlohmann::json genHousesArgs(const HouseCounts& n, std::uint64_t seed, const std::filesystem::path& out, int threads);

nlohmann::json genTasksArgs(const std::filesystem::path& houses, const std::filesystem::path& out, std::uint64_t seed,
                            int vln_per_house, int ndh_per_house, int threads);

}  // namespace emnav::tools
