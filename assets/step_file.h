// The data section of an ISO 10303-21 ("STEP") text file, as IFC exporters write it: every
// simple entity instance `#id = TYPE(arg, ...);` with its type (upper case) and top-level
// arguments as written (strings quoted, lists in parentheses, references as #n). Exporters
// differ in spacing ("IFCSPACE (" in Allplan's IFC2x, "IFCSPACE(" in most), line breaks inside an
// instance and comments; the grammar allows all of them. The header's FILE_SCHEMA is kept (the
// schema decides what can be read: assimp 5.2 has no IFC4).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::assets {

struct StepEntity {
  std::string type;               // "IFCSPACE"
  std::vector<std::string> args;  // top-level arguments, as written ("'Küche'", "#12", "(#3,#4)", "$")
};

struct StepFile {
  std::string schema;                   // FILE_SCHEMA's first name, upper case ("IFC2X3", "IFC4"); "" if none
  std::map<long, StepEntity> entities;  // by instance id
  // The instances of one type, in id order (pointers into this file: keep it alive).
  std::vector<std::pair<long, const StepEntity*>> ofType(const std::string& type) const;
};

// A file that cannot be read, or is not STEP text (ifcXML, ifcZIP), gives an empty StepFile.
StepFile readStepFile(const std::filesystem::path& file);
// The header's FILE_SCHEMA alone (upper case), read from the file's start; "" if none.
std::string readStepSchema(const std::filesystem::path& file);
StepFile parseStep(const std::string& text);

// A STEP string argument ('...') decoded to UTF-8 (decodeStepString); "" for $ or anything else.
std::string stepString(const std::string& arg);
// A reference argument (#12) as its id; -1 otherwise.
long stepReference(const std::string& arg);
// A list argument ((#1,#2) or ('a','b')) as its items; empty otherwise.
std::vector<std::string> stepList(const std::string& arg);
// A real or integer argument; `fallback` for $ or anything else.
double stepNumber(const std::string& arg, double fallback);

// ISO 10303-21 string encoding to UTF-8: \S\c (c + 128, ISO 8859-1), \X\hh (one 8-bit
// character), \X2\hhhh...\X0\ (UTF-16), \X4\hhhhhhhh...\X0\ (UTF-32), '' (a quote) and \\.
// The FZK-Haus writes "Küche" as K\S\|che. Malformed escapes are kept as written.
std::string decodeStepString(const std::string& s);

}  // namespace emnav::assets
