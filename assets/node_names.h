// Object categories and export names derived from mesh node names, so that a mesh without a
// semantics sidecar still gets objects ("Chair_03" -> "chair", "IfcWallStandardCase_Wand-1"
// -> "wall") and so that a saved scene's nodes can be matched again on import.
#pragma once

#include "assets/scene.h"

#include <string>
#include <vector>

namespace emnav::assets {

// Category from a node name: IFC class names map to plain words (IfcWall* -> "wall",
// IfcSlab -> "slab", IfcFurnishingElement -> "furniture", ...); other names are split at
// camelCase and separators, lower-cased, and trailing numeric or GUID-like parts dropped
// ("Chair_03", "chair.001", "DiningTable-2" -> "chair", "chair", "dining_table").
// Returns "" for names that carry no category (empty, "Mesh", "defaultobject", "Object_5",
// assimp's "$AssimpFbx$" helpers, IfcMappedItem, ...): such nodes inherit from their parent.
std::string categoryFromNodeName(const std::string& node_name);

// The node name the exporter gives each object (index i is objects[i]): the object's name
// with whitespace replaced, made unique by appending "_<id>" where needed; "<category>_<id>"
// for unnamed objects. The sidecar records these so that re-import matches them.
std::vector<std::string> exportNodeNames(const Scene& scene);

// The node that holds triangles belonging to no object in files emnav writes.
inline const char* kUnassignedNode = "emnav_unassigned";

}  // namespace emnav::assets
