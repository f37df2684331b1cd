// What assimp does not hand over from an IFC (ISO 10303-21 "STEP") file, read from its text:
// the spaces (IfcSpace: rooms) with their names, since assimp names a space's node
// "IfcSpace_<Name>_<GlobalId>" with the short Name ("1", "2", ...) while the room's name
// ("Küche") is the LongName attribute; and STEP's string escapes decoded to UTF-8.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace emnav::assets {

// ISO 10303-21 string encoding to UTF-8: \S\c (c + 128, ISO 8859-1), \X\hh (one 8-bit
// character), \X2\hhhh...\X0\ (UTF-16), \X4\hhhhhhhh...\X0\ (UTF-32), '' (a quote) and \\.
// The FZK-Haus writes "Küche" as K\S\|che. Malformed escapes are kept as written.
std::string decodeIfcString(const std::string& s);

struct IfcSpace {
  std::string name;       // Name, decoded ("1")
  std::string long_name;  // LongName, decoded ("Küche"); may be empty
  bool external = false;  // InteriorOrExteriorSpace = .EXTERNAL.
};

// The IfcSpace entities of an IFC file by GlobalId. A file that cannot be read, or is not
// STEP text (ifcXML, ifcZIP), gives an empty map: the spaces are then named by their nodes.
std::map<std::string, IfcSpace> readIfcSpaces(const std::filesystem::path& file);

}  // namespace emnav::assets
