// Room types as region labels (R2R / Matterport style: "kitchen", "living room", ...) and the
// names people give rooms, in one table: an imported room called "Küche", "Kitchen 2",
// "Wohnküche" or "kitchenette" is a kitchen. English and German names; outdoor rooms
// (terrace, balcony, garden, roof) are marked, since they are regions of their own kind (no
// ceiling, and not "inside the house" for instructions or coverage figures).
#pragma once

#include <string>
#include <vector>

namespace emnav::assets {

struct RoomType {
  const char* label;  // the region label emnav writes
  bool outdoor;
  std::vector<const char*> names;  // lower-case names and name endings that mean this type
};

// Every room type, the generator's twelve first (scenes/floor_plan.h roomLabel) and then
// those real homes add (garage, landing, storage, gym, terrace, balcony, garden, roof, outdoor).
const std::vector<RoomType>& roomTypes();

// The label of a room name: the type whose name equals the whole name, else one of its
// words, else the end of a German compound word ("Kinderschlafzimmer" -> bedroom), ignoring
// case, digits and punctuation ("Master Bedroom 2", "WC-1"); "" when nothing matches.
std::string roomLabelFromName(const std::string& name);

// Rooms people pass through to reach others (hallway, landing, stairs, corridor, lobby,
// entryway): common space between dwellings, no part of an open plan.
bool isCirculationLabel(const std::string& label);

// The room type of a label, or nullptr for a label no type has.
const RoomType* roomTypeOfLabel(const std::string& label);

}  // namespace emnav::assets
