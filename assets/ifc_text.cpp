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
  return spaces;
}

}  // namespace emnav::assets
