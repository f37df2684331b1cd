// The furniture categories emnav knows ("bed", "coffee table", ...): the plain names, no
// geometry, in the assets layer so that importers can map a mesh's furniture names onto them
// ("Chair_03" -> "chair") as well as the procedural generator (scenes/furniture_kinds.h),
// whose table of kinds is checked against this list: the generator draws the first categories,
// in this order; the ones after them (washbasin, fireplace, car, ...) are what real homes have
// and the generator does not draw yet.
#pragma once

#include <string>
#include <vector>

namespace emnav::assets {

// Every furniture category, lower case with spaces ("washing machine"), in a fixed order.
const std::vector<std::string>& furnitureCategoryNames();

// The category of a furniture name as files give it, English or German and some French,
// Italian, Spanish and Dutch ("Doppelbett", "Buerostuhl", "Waschbecken-2", "office chair";
// assets/name_match.h), a name its exporter cut short ("Kuechenschra...") by its start; "" for
// none.
std::string furnitureCategoryFromName(const std::string& name);

}  // namespace emnav::assets
