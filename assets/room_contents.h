// A room's type from what is in it, for rooms whose name says nothing (unnamed Sweet Home 3D
// rooms, numbered IFC spaces, segmented rooms): what each kind of room is for, told by the
// fixtures and furniture that use needs, strongest first:
//   outdoors (room_outdoors.h)               -> balcony when under 2.5 m deep, else terrace
//   a car, or a door 2.1 m wide or more      -> garage (house doors are at most 1.8 m)
//   bathtub or shower                        -> bathroom
//   toilet (without either)                  -> toilet when small (under 4 m²), else bathroom
//   stove, fridge, dishwasher, kitchen sink or kitchen cabinets (no washbasin)
//                                            -> kitchen; with a sofa or a tv it is an open plan,
//                                               which people name after its living room
//   washbasin (no bed)                       -> bathroom
//   bed                                      -> bedroom
//   storage only (wardrobes, shelves, cabinets), under 8 m², one door -> closet
//   desks and books outweighing sofas, tv, fireplace, piano, armchairs -> office, else living room
//   dining table with at least 2 chairs      -> dining room
//   washing machine or dryer                 -> laundry room
//   exercise machines                        -> gym
//   stairs taking half its floor             -> stairs
//   long and narrow (under 2 m wide, 2.5 times as long) with 3 doors or more -> hallway
//   stairs and nothing else                  -> hallway (stairs rise from halls and landings)
// and where no category said anything:
//   boxes as deep and high as worktops, 2 m of them -> kitchen (kitchens drawn with plain boxes)
//   3 doors or more and under 3 m² a door    -> hallway (door approaches take the floor)
//   empty, one door or none, under 2.5 m², in a file that draws its fixtures -> closet
// Furniture categories are assets/furniture_categories.h's, the one table of imports and the
// generator.
#pragma once

#include "assets/scene.h"

#include <map>
#include <string>

namespace emnav::assets {

// The room type ("bedroom", ...) of scene.regions[region] from its objects (Object::region)
// and the doors on its outline; "" when nothing in it says.
std::string roomTypeFromContents(const Scene& scene, int region);

// The region's number of pieces of furniture (objects that are not part of the building:
// walls, floors, doors, windows, lights and the like are not counted).
int furnitureCount(const Scene& scene, int region);

// The region's pieces of furniture by category ("bed": 1, "chair": 4).
std::map<std::string, int> furnitureCategoryCounts(const Scene& scene, int region);

}  // namespace emnav::assets
