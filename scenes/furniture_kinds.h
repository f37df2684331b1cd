// Furniture kinds: one table row per category the generator places, holding everything that
// differs between kinds (how many shape variants make() picks from, whether it has a front
// that sticks out, how its sizes and paints are drawn, and how its geometry is built), so a
// kind is added or changed in one place. The row names are the assets layer's list of
// furniture categories (assets/furniture_categories.h), in its order; the table checks that.
//
// Asking for a kind that is not in the table is a bug in the generator, not bad input: it
// is an EMNAV_CHECK (exit code 3).
#pragma once

#include "scenes/furniture.h"

#include <string>
#include <vector>

namespace emnav::scenes {

class Parts;      // scenes/furniture_parts.h: boxes and cylinders in an item's local frame
class ItemDraws;  // furniture_kinds.cpp: the random draws of a new item's variant, sizes, paints

struct FurnitureKind {
  const char* name;
  // Shape variants make() picks from at random when none is asked for (1: one shape, no
  // draw). A preset may ask for one beyond them (an office chair is chair variant 2, a
  // kitchen sink sink variant 2); a fridge's width picks its variant.
  int variants;
  // Handles, knobs or doors stick out of the front: the body is built that much shallower so
  // that the whole piece stays inside its footprint.
  bool fronted;
  void (*draw)(Item& item, ItemDraws& draws);     // sizes and paints
  void (*build)(const Item& item, Parts& parts);  // geometry
};

// The table, one row per category of furnitureCategories().
const std::vector<FurnitureKind>& furnitureKinds();
// The row of category `name`; an unknown name is an EMNAV_CHECK failure.
const FurnitureKind& furnitureKind(const std::string& name);

// A new item of kind `name`, or of one of the presets placement asks for by name ("office
// chair", "wall cabinet", "kitchen sink"), in room `room`: its detail seed, variant (`variant`
// when >= 0), sizes and paints drawn from `rng` in a fixed order; placement comes later.
Item makeItem(const std::string& name, const FloorPlan& plan, const Room& room, const HouseStyle& style, Rng& rng,
              int variant = -1);

}  // namespace emnav::scenes
