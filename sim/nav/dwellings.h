// Dwellings: which rooms make one home, so that a building of flats is judged flat by flat.
// Rooms are joined by the doors between them (objects of category "door" with a room 0.3 m out
// from each face, at its floor) and by stairs and ramps (across storeys). A dwelling
// has its own kitchen (what makes a dwelling, in building codes: its own cooking, with its own
// entrance): with fewer than two kitchens the building is one dwelling of every room; with more,
// each room belongs to the kitchen nearest it through doors (ties: to none), and a hallway,
// landing or stair room whose doors lead into two dwellings is common space (a stairwell, a
// gallery), in none. Dwellings no door joins (the halves of a semi-detached house) stay apart.
// Where the file groups its rooms (IfcZone: Region::zone) into two or more homes, those are the
// dwellings (rooms in other zones or none are in none). Where fewer than two rooms are kitchens (a kitchenette in the
// living room goes unnamed), the groups of rooms doors join are the dwellings when two or more of them are homes (a
// room to live or sleep in and one to wash in: a terrace of maisonettes entered each from outside); rooms in other
// groups (a garage entered from the drive) are then in none.
#pragma once

#include "assets/scene.h"
#include "sim/nav/nav_graph.h"

#include <nlohmann/json.hpp>

#include <vector>

namespace emnav::sim {

// Region indices per dwelling (each ascending), dwellings ordered by their smallest room.
std::vector<std::vector<int>> findDwellings(const assets::Scene& scene);

// Rooms joined by a door, a stair or a ramp: adjacency lists of region indices.
std::vector<std::vector<int>> roomDoors(const assets::Scene& scene);

// The graph's nodes per dwelling (by the node's room; a single dwelling has every node) and
// the largest share of them in one component: [{"rooms": [names], "nodes": N,
// "largest_share": s}]. Nodes in common space are in no dwelling.
nlohmann::json unitStats(const assets::Scene& scene, const NavGraph& g, const std::vector<std::vector<int>>& dwellings);

}  // namespace emnav::sim
