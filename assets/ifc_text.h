// What assimp does not hand over from an IFC file, read from its STEP text (step_file.h): the
// spaces (IfcSpace: rooms) with their names, since assimp names a space's node
// "IfcSpace_<Name>_<GlobalId>" with the short Name ("1", "2", ...) while the room's name
// ("Küche") is the LongName attribute.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace emnav::assets {

struct IfcSpace {
  std::string name;       // Name, decoded ("1")
  std::string long_name;  // LongName, decoded ("Küche"); may be empty
  bool external = false;  // InteriorOrExteriorSpace = .EXTERNAL.
  // The IfcZone an IfcRelAssignsToGroup puts it in (its Name, or "zone #id" when it has
  // none): how exporters group a dwelling's spaces; "" when in none (the first zone if several).
  std::string zone;
};

// The IfcSpace entities of an IFC file by GlobalId, with their zones. A file that cannot be read, or is not
// STEP text (ifcXML, ifcZIP), gives an empty map: the spaces are then named by their nodes.
std::map<std::string, IfcSpace> readIfcSpaces(const std::filesystem::path& file);

}  // namespace emnav::assets
