#include "scenes/layouts.h"

#include "assets/core/error.h"
#include "scenes/classic_layout.h"
#include "scenes/home_layout.h"

namespace emnav::scenes {

const std::vector<std::string>& floorPlanGenerators() {
  static const std::vector<std::string> names = {"classic", "homes"};
  return names;
}

FloorPlan generateFloorPlan(const FloorPlanParams& p, Rng& rng) {
  if (p.min_rooms < 1 || p.max_rooms > 12 || p.min_rooms > p.max_rooms)
    throw Error("--min-rooms/--max-rooms",
                "need 1 <= min <= max <= 12, got " + std::to_string(p.min_rooms) + ".." + std::to_string(p.max_rooms));
  if (p.generator == "homes") return generateHomeLayout(p, rng);
  if (p.generator != "classic") throw Error("--generator", "need classic or homes, got '" + p.generator + "'");
  if (p.floors < 1 || p.floors > 2)
    throw Error("--floors", "the classic generator makes 1 or 2 floors, got " + std::to_string(p.floors));
  return generateClassicLayout(p, rng);
}

}  // namespace emnav::scenes
