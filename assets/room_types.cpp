#include "assets/room_types.h"

#include "assets/name_match.h"

namespace emnav::assets {

const std::vector<RoomType>& roomTypes() {
  // Longer, more specific names are matched before shorter ones regardless of their row (see
  // roomLabelFromName), so "schlafzimmer" wins over "zimmer"-less rows and "wohnküche" is a
  // kitchen through its ending "küche".
  static const std::vector<RoomType> table = {
      {"living room",
       false,
       {"living room", "living", "lounge", "family room", "sitting room", "wohnzimmer", "wohnen", "wohnraum", "stube"}},
      {"kitchen", false, {"kitchen", "kitchenette", "küche", "kueche", "kochen", "kochnische"}},
      {"dining room", false, {"dining room", "dining", "esszimmer", "essen", "essbereich", "speisezimmer"}},
      {"bedroom",
       false,
       {"bedroom", "master bedroom", "guest room", "nursery", "kids room", "schlafzimmer", "schlafen", "kinderzimmer",
        "gästezimmer", "gaestezimmer", "schlafraum"}},
      {"bathroom", false, {"bathroom", "bath", "shower room", "shower", "bad", "badezimmer", "dusche", "duschbad"}},
      {"toilet", false, {"toilet", "wc", "restroom", "lavatory", "powder room", "gäste-wc", "toilette"}},
      {"office",
       false,
       {"office", "study", "work room", "library", "büro", "buero", "arbeitszimmer", "arbeiten", "bibliothek"}},
      {"hallway", false, {"hallway", "hall", "corridor", "passage", "flur", "diele", "gang", "korridor"}},
      {"laundry room",
       false,
       {"laundry room", "laundry", "utility room", "utility", "hauswirtschaftsraum", "waschküche", "waschkueche",
        "hwr"}},
      {"closet",
       false,
       {"closet", "wardrobe", "walk-in closet", "dressing room", "ankleide", "ankleidezimmer", "schrankraum"}},
      {"entryway",
       false,
       {"entryway", "entry", "entrance", "foyer", "lobby", "vestibule", "eingang", "windfang", "vorraum"}},
      {"stairs", false, {"stairs", "stair", "staircase", "stairwell", "treppe", "treppenhaus", "treppenraum"}},
      {"garage", false, {"garage", "carport", "car port"}},
      {"landing", false, {"landing", "gallery", "galerie", "empore", "podest"}},
      {"storage",
       false,
       {"storage", "store room", "storeroom", "pantry", "cellar", "basement", "attic", "abstellraum", "abstellkammer",
        "lager", "keller", "speisekammer", "dachboden", "technik", "heizung"}},
      {"terrace", true, {"terrace", "patio", "deck", "porch", "veranda", "terrasse"}},
      {"balcony", true, {"balcony", "loggia", "balkon"}},
      {"garden", true, {"garden", "yard", "backyard", "lawn", "garten", "hof"}},
      {"roof", true, {"roof", "roof terrace", "dach", "dachterrasse"}},
      {"outdoor", true, {"outdoor", "outdoors", "outside", "exterior", "außen", "aussen", "außenbereich"}},
  };
  return table;
}

std::string roomLabelFromName(const std::string& name) {
  const int row = matchName(name, roomTypes().size(),
                            [](std::size_t i) -> const std::vector<const char*>& { return roomTypes()[i].names; });
  return row < 0 ? "" : roomTypes()[std::size_t(row)].label;
}

const RoomType* roomTypeOfLabel(const std::string& label) {
  for (const RoomType& t : roomTypes())
    if (label == t.label) return &t;
  return nullptr;
}

}  // namespace emnav::assets
