#include "assets/room_types.h"

#include "assets/name_match.h"

#include <string>

namespace emnav::assets {

const std::vector<RoomType>& roomTypes() {
  // Longer, more specific names are matched before shorter ones regardless of their row (see
  // roomLabelFromName), so "schlafzimmer" wins over "zimmer"-less rows and "wohnküche" is a
  // kitchen through its ending "küche".
  // Names in English, German, Italian, French, Spanish, Dutch, Russian and Chinese: the languages
  // Sweet Home 3D homes and IFC models are commonly written in. Accents count ("séjour"), case
  // does not (name_match.h folds Latin and Cyrillic capitals); names are written folded (an
  // apostrophe is a space: "salle d eau").
  static const std::vector<RoomType> table = {
      {"living room",
       false,
       {"living room", "living",          "lounge",        "family room",   "sitting room", "wohnzimmer", "wohnen",
        "wohnraum",    "stube",           "soggiorno",     "salotto",       "salone",       "sala",       "séjour",
        "salon",       "salle de séjour", "pièce à vivre", "sala de estar", "salón",        "estar",      "woonkamer",
        "zitkamer",    "huiskamer",       "гостиная",      "зал",           "客厅",         "起居室",     "起居厅"}},
      {"kitchen",
       false,
       {"kitchen", "kitchenette", "küche", "kueche", "kochen", "kochnische", "cucina", "cucinotto", "angolo cottura",
        "cuisine", "cocina", "keuken", "кухня", "厨房"}},
      {"dining room",
       false,
       {"dining room", "dining", "esszimmer", "essen", "essbereich", "speisezimmer", "sala da pranzo", "zona pranzo",
        "salle à manger", "comedor", "eetkamer", "столовая", "餐厅", "饭厅"}},
      {"bedroom", false, {"bedroom",      "master bedroom", "guest room",
                          "nursery",      "kids room",      "schlafzimmer",
                          "schlafen",     "kinderzimmer",   "gästezimmer",
                          "gaestezimmer", "schlafraum",     "camera da letto",
                          "camera",       "cameretta",      "camera matrimoniale",
                          "chambre",      "chambre d amis", "dormitorio",
                          "habitación",   "recámara",       "alcoba",
                          "slaapkamer",   "kinderkamer",    "спальня",
                          "детская",      "卧室",           "主卧",
                          "次卧",         "睡房",           "儿童房"}},
      {"bathroom",
       false,
       {"bathroom", "bath", "shower room", "shower", "bad", "badezimmer", "dusche", "duschbad", "bagno",
        "salle de bain", "salle de bains", "salle d eau", "baño", "cuarto de baño", "badkamer", "ванная",
        "ванная комната", "浴室", "卫浴"}},
      {"toilet",
       false,
       {"toilet", "wc", "restroom", "lavatory", "powder room", "gäste-wc", "toilette", "toilettes", "bagno di servizio",
        "aseo", "servicio", "туалет", "санузел", "卫生间", "洗手间", "厕所"}},
      {"office", false, {"office",   "study",      "work room", "library",      "büro",    "buero",    "arbeitszimmer",
                         "arbeiten", "bibliothek", "studio",    "ufficio",      "bureau",  "despacho", "oficina",
                         "estudio",  "kantoor",    "werkkamer", "studeerkamer", "кабинет", "书房",     "办公室"}},
      {"hallway",
       false,
       {"hallway", "hall", "corridor", "passage", "flur", "diele", "gang", "korridor", "corridoio", "disimpegno",
        "couloir", "dégagement", "pasillo", "distribuidor", "hal", "коридор", "走廊", "过道"}},
      {"laundry room",
       false,
       {"laundry room", "laundry", "utility room", "utility", "hauswirtschaftsraum", "waschküche", "waschkueche", "hwr",
        "lavanderia", "buanderie", "lavadero", "bijkeuken", "washok", "прачечная", "洗衣房"}},
      {"closet",
       false,
       {"closet", "wardrobe", "walk-in closet", "dressing room", "ankleide", "ankleidezimmer", "schrankraum",
        "cabina armadio", "placard", "dressing", "vestidor", "armario", "inloopkast", "kast", "гардеробная", "衣帽间"}},
      {"entryway",
       false,
       {"entryway", "entry", "entrance", "foyer", "lobby", "vestibule", "eingang", "windfang", "vorraum", "ingresso",
        "entrée", "recibidor", "vestíbulo", "entrada", "entree", "прихожая", "холл", "门厅", "玄关"}},
      {"stairs",
       false,
       {"stairs", "stair", "staircase", "stairwell", "treppe", "treppenhaus", "treppenraum", "scala", "scale",
        "vano scala", "escalier", "cage d escalier", "escalera", "trap", "trappenhuis", "лестница", "楼梯", "楼梯间"}},
      {"garage", false, {"garage", "carport", "car port", "box auto", "garaje", "гараж", "车库"}},
      {"landing",
       false,
       {"landing", "gallery", "galerie", "empore", "podest", "pianerottolo", "palier", "rellano", "overloop",
        "лестничная площадка", "平台"}},
      {"storage", false, {"storage",      "store room",  "storeroom",     "pantry",      "cellar",   "basement",
                          "attic",        "abstellraum", "abstellkammer", "lager",       "keller",   "speisekammer",
                          "dachboden",    "technik",     "heizung",       "ripostiglio", "cantina",  "soffitta",
                          "sottotetto",   "dispensa",    "cellier",       "cave",        "grenier",  "débarras",
                          "garde-manger", "trastero",    "despensa",      "sótano",      "desván",   "berging",
                          "kelder",       "zolder",      "voorraadkast",  "кладовая",    "кладовка", "подвал",
                          "чердак",       "储藏室",      "储物间",        "地下室",      "阁楼"}},
      {"gym",
       false,
       {"gym", "home gym", "fitness room", "exercise room", "workout room", "fitnessraum", "trainingsraum", "palestra",
        "salle de sport", "gimnasio", "fitnessruimte", "спортзал", "健身房"}},
      {"terrace",
       true,
       {"terrace", "patio", "deck", "porch", "veranda", "terrasse", "terrazzo", "terrazza", "terraza", "terras",
        "терраса", "露台"}},
      {"balcony", true, {"balcony", "loggia", "balkon", "balcone", "balcon", "balcón", "балкон", "阳台"}},
      {"garden",
       true,
       {"garden", "yard", "backyard", "lawn", "garten", "hof", "giardino", "jardin", "jardín", "tuin", "сад", "花园"}},
      {"roof",
       true,
       {"roof", "roof terrace", "dach", "dachterrasse", "tetto", "toit", "tejado", "dak", "крыша", "屋顶"}},
      {"outdoor",
       true,
       {"outdoor", "outdoors", "outside", "exterior", "außen", "aussen", "außenbereich", "esterno", "extérieur",
        "buiten", "улица", "室外"}},
  };
  return table;
}

namespace {

int roomRow(const std::string& name) {
  return matchName(name, roomTypes().size(),
                   [](std::size_t i) -> const std::vector<const char*>& { return roomTypes()[i].names; });
}

}  // namespace

std::string roomLabelFromName(const std::string& name) {
  int row = roomRow(name);
  if (row < 0) {
    // A compound of a known name and a word for "room" (German Kellerraum, Technikraum,
    // Heizungsraum; Dutch ...kamer): the room is what its first part names. German joins the
    // parts with an s ("Heizungs-raum").
    for (const char* head : {"raum", "zimmer", "kammer", "kamer", "room"}) {
      const std::string f = foldName(name), h = head;
      if (f.size() <= h.size() + 2 || f.compare(f.size() - h.size(), h.size(), h) != 0) continue;
      std::string first = f.substr(0, f.size() - h.size());
      while (!first.empty() && (first.back() == ' ' || first.back() == '-')) first.pop_back();
      row = roomRow(first);
      if (row < 0 && first.size() > 3 && first.back() == 's') row = roomRow(first.substr(0, first.size() - 1));
      if (row >= 0) break;
    }
  }
  return row < 0 ? "" : roomTypes()[std::size_t(row)].label;
}

bool isCirculationLabel(const std::string& label) {
  return label == "hallway" || label == "landing" || label == "stairs" || label == "corridor" || label == "lobby" ||
         label == "entryway";
}

const RoomType* roomTypeOfLabel(const std::string& label) {
  for (const RoomType& t : roomTypes())
    if (label == t.label) return &t;
  return nullptr;
}

}  // namespace emnav::assets
