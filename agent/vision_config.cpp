#include "agent/vision_config.h"

#include "assets/core/error.h"

namespace emnav::agent {

nlohmann::json toJson(const VisionNetConfig& c) { return fieldsToJson(c); }

nlohmann::json toJson(const VisionTrainConfig& c) { return fieldsToJson(c); }

VisionNetConfig visionNetConfigFromJson(const nlohmann::json& j, const std::string& where) {
  VisionNetConfig c;
  readFields(j, where, c);
  if (c.width < 16 || c.height < 16 || c.width > 1024 || c.height > 1024)
    throw Error(where, "width and height must be in [16, 1024]");
  if (c.feature_dim <= 0) throw Error(where, "feature_dim must be positive");
  if (c.depth_rows <= 0 || c.depth_cols <= 0) throw Error(where, "depth_rows and depth_cols must be positive");
  if (c.num_room_types < 0 || c.num_categories < 0) throw Error(where, "head sizes must not be negative");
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
  if (c.epochs < 0) throw Error(where, "epochs must not be negative");
  if (c.batch_size <= 0) throw Error(where, "batch_size must be positive");
  if (!(c.learning_rate > 0)) throw Error(where, "learning_rate must be positive");
  if (!(c.vfov_degrees > 1 && c.vfov_degrees < 179)) throw Error(where, "vfov_degrees must be in (1, 179)");
  if (c.threads <= 0 || c.torch_threads <= 0) throw Error(where, "threads and torch_threads must be positive");
  if (c.views_per_node < 1 || c.views_per_node > 36) throw Error(where, "views_per_node must be in [1, 36]");
  if (!(c.color_jitter >= 0 && c.color_jitter < 1)) throw Error(where, "color_jitter must be in [0, 1)");
  if (!(c.object_min_fraction > 0 && c.object_min_fraction < 1))
    throw Error(where, "object_min_fraction must be in (0, 1)");
  if (!(c.room_view_min_fraction > 0 && c.room_view_min_fraction < 1))
    throw Error(where, "room_view_min_fraction must be in (0, 1)");
  if (!(c.depth_weight >= 0 && c.object_weight >= 0 && c.room_weight >= 0 && c.view_room_weight >= 0))
    throw Error(where, "loss weights must not be negative");
  return c;
}

}  // namespace emnav::agent
