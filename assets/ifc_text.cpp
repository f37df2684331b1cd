#include "assets/ifc_text.h"

#include "assets/step_file.h"

namespace emnav::assets {

std::map<std::string, IfcSpace> readIfcSpaces(const std::filesystem::path& file) {
  std::map<std::string, IfcSpace> spaces;
  // IfcSpace(GlobalId, OwnerHistory, Name, Description, ObjectType, ObjectPlacement,
  //          Representation, LongName, CompositionType, InteriorOrExteriorSpace, ...)
  const StepFile step = readStepFile(file);  // ofType points into it
  for (const auto& [id, e] : step.ofType("IFCSPACE")) {
    const std::string guid = stepString(e->args.empty() ? "" : e->args[0]);
    if (guid.empty()) continue;
    IfcSpace s;
    s.name = e->args.size() > 2 ? stepString(e->args[2]) : "";
    s.long_name = e->args.size() > 7 ? stepString(e->args[7]) : "";
    s.external = e->args.size() > 9 && e->args[9] == ".EXTERNAL.";
    spaces[guid] = s;
  }
  // IfcRelAssignsToGroup(GlobalId, OwnerHistory, Name, Description, RelatedObjects,
  //                      RelatedObjectsType, RelatingGroup): spaces into an IfcZone.
  for (const auto& [id, e] : step.ofType("IFCRELASSIGNSTOGROUP")) {
    if (e->args.size() < 7) continue;
    const long group = stepReference(e->args[6]);
    const auto g = step.entities.find(group);
    if (g == step.entities.end() || g->second.type != "IFCZONE") continue;
    std::string zone = g->second.args.size() > 2 ? stepString(g->second.args[2]) : "";
    if (zone.empty()) zone = "zone #" + std::to_string(group);
    for (const std::string& item : stepList(e->args[4])) {
      const auto o = step.entities.find(stepReference(item));
      if (o == step.entities.end() || o->second.type != "IFCSPACE" || o->second.args.empty()) continue;
      auto it = spaces.find(stepString(o->second.args[0]));
      if (it != spaces.end() && it->second.zone.empty()) it->second.zone = zone;
    }
  }
  return spaces;
}

}  // namespace emnav::assets
