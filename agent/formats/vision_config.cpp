#include "agent/formats/vision_config.h"

#include "assets/core/error.h"

namespace emnav::agent {

nlohmann::json toJson(const VisionNetConfig& c) { return fieldsToJson(c); }

nlohmann::json toJson(const VisionTrainConfig& c) { return fieldsToJson(c); }

VisionNetConfig visionNetConfigFromJson(const nlohmann::json& j, const std::string& where) {
  VisionNetConfig c;
  readFields(j, where, c);
  if (!c.room_types.empty() && int(c.room_types.size()) != c.num_room_types)
    throw Error(where, "room_types has " + std::to_string(c.room_types.size()) + " names but num_room_types is " +
                           std::to_string(c.num_room_types));
  if (!c.categories.empty() && int(c.categories.size()) != c.num_categories)
    throw Error(where, "categories has " + std::to_string(c.categories.size()) + " names but num_categories is " +
                           std::to_string(c.num_categories));
  return c;
}

VisionTrainConfig visionTrainConfigFromJson(const nlohmann::json& j, const std::string& where) {
  VisionTrainConfig c;
  readFields(j, where, c);
  return c;
}

}  // namespace emnav::agent
