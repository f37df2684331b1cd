#include "assets/furniture_categories.h"

#include "assets/name_match.h"

namespace emnav::assets {

const std::vector<std::string>& furnitureCategoryNames() {
  static const std::vector<std::string> v = {
      "bed", "nightstand", "wardrobe", "dresser", "desk", "chair", "sofa", "armchair", "coffee table", "tv", "tv stand",
      "bookshelf", "dining table", "fridge", "stove", "sink", "counter", "toilet", "bathtub", "shower",
      "washing machine", "dryer", "plant", "lamp", "rug", "painting", "mirror", "cabinet", "side table", "shelf",
      "laundry basket", "shoe rack", "coat rack", "bench",
      // Real homes have these; the generator does not draw them (yet).
      "washbasin", "dishwasher", "kitchen cabinet", "fireplace", "piano", "stool", "exercise machine", "car",
      "garage door", "radiator"};
  return v;
}

namespace {

// The names real files give furniture (IFC element names, exports in English and German),
// by category; a category's own name always matches.
struct Synonyms {
  const char* category;
  std::vector<const char*> names;
};

const std::vector<Synonyms>& synonyms() {
  static const std::vector<Synonyms> table = {
      {"bed", {"bed", "double bed", "single bed", "bunk bed", "bett", "doppelbett", "einzelbett", "kinderbett"}},
      {"nightstand", {"nightstand", "night stand", "bedside table", "nachttisch", "nachtkaestchen", "nachtkästchen"}},
      {"wardrobe", {"wardrobe", "closet", "kleiderschrank", "schrank"}},
      {"dresser", {"dresser", "chest of drawers", "kommode"}},
      {"desk", {"desk", "office desk", "writing desk", "schreibtisch", "buerotisch", "bürotisch"}},
      {"chair", {"chair", "office chair", "stuhl", "buerostuhl", "bürostuhl", "drehstuhl"}},
      {"sofa", {"sofa", "couch", "settee", "sofa bed", "sitzgruppe"}},
      {"armchair", {"armchair", "easy chair", "recliner", "sessel", "ohrensessel"}},
      {"coffee table", {"coffee table", "couchtisch", "wohnzimmertisch"}},
      {"tv", {"tv", "television", "fernseher", "fernsehgeraet", "fernsehgerät"}},
      {"tv stand", {"tv stand", "tv unit", "tv-schrank", "fernsehschrank", "lowboard"}},
      {"bookshelf", {"bookshelf", "bookcase", "buecherregal", "bücherregal"}},
      {"dining table", {"dining table", "table", "esstisch", "tisch", "esszimmertisch", "kuechentisch", "küchentisch"}},
      {"fridge", {"fridge", "refrigerator", "kuehlschrank", "kühlschrank"}},
      {"stove", {"stove", "cooker", "oven", "range", "herd", "backofen", "kochfeld"}},
      {"sink", {"sink", "kitchen sink", "spuele", "spüle", "evier", "évier", "lavello", "fregadero", "gootsteen"}},
      {"counter", {"counter", "worktop", "kitchen counter", "arbeitsplatte", "kuechenzeile", "küchenzeile"}},
      {"washbasin",
       {"washbasin", "wash basin", "basin", "hand basin", "vanity", "lavabo", "waschbecken", "waschtisch",
        "handwaschbecken", "lavandino", "wastafel"}},
      {"toilet", {"toilet", "wc", "lavatory", "toilette", "klosett"}},
      {"bathtub",
       {"bathtub", "bath tub", "bath", "fitted bath", "tub", "badewanne", "wanne", "baignoire", "vasca", "bañera",
        "bad kuip"}},
      {"shower", {"shower", "shower tray", "dusche", "duschwanne", "duschtasse"}},
      {"washing machine", {"washing machine", "washer", "waschmaschine"}},
      {"dryer", {"dryer", "tumble dryer", "trockner", "waeschetrockner", "wäschetrockner"}},
      {"plant", {"plant", "pflanze", "zimmerpflanze", "blumentopf"}},
      {"lamp", {"lamp", "floor lamp", "light", "lampe", "stehlampe", "leuchte"}},
      {"rug", {"rug", "carpet", "teppich"}},
      {"painting", {"painting", "picture", "poster", "bild", "gemaelde", "gemälde"}},
      {"mirror", {"mirror", "spiegel"}},
      {"cabinet", {"cabinet", "cupboard", "haengeschrank", "hängeschrank", "unterschrank", "sideboard"}},
      {"kitchen cabinet",
       {"kitchen cabinet", "kitchen upper cabinet", "kitchen unit", "kuechenschrank", "küchenschrank",
        "kuechenunterschrank", "küchenunterschrank", "kuechenoberschrank", "küchenoberschrank"}},
      {"dishwasher",
       {"dishwasher", "dish washer", "geschirrspueler", "geschirrspüler", "spuelmaschine", "spülmaschine",
        "lave vaisselle", "lavastoviglie", "lavavajillas", "vaatwasser"}},
      {"fireplace",
       {"fireplace", "stove fireplace", "wood stove", "kamin", "kaminofen", "cheminee", "cheminée", "camino",
        "chimenea", "open haard"}},
      {"piano", {"piano", "grand piano", "upright piano", "klavier", "fluegel", "flügel"}},
      {"stool", {"stool", "bar stool", "hocker", "barhocker", "tabouret", "sgabello", "taburete", "kruk"}},
      {"exercise machine",
       {"treadmill", "rowing machine", "exercise bike", "home trainer", "cross trainer", "laufband", "rudergeraet",
        "rudergerät", "rudermaschine", "heimtrainer", "ergometer", "crosstrainer"}},
      {"car", {"car", "auto", "pkw", "voiture", "coche", "automobile"}},
      {"radiator",
       {"radiator", "hot water radiator", "electric radiator", "heizkoerper", "heizkörper", "radiateur", "termosifone",
        "radiador"}},
      {"side table", {"side table", "end table", "beistelltisch"}},
      {"shelf", {"shelf", "shelving", "rack", "regal", "wandregal"}},
      {"laundry basket", {"laundry basket", "waeschekorb", "wäschekorb"}},
      {"shoe rack", {"shoe rack", "schuhregal", "schuhschrank"}},
      {"coat rack", {"coat rack", "coat stand", "garderobe", "kleiderstaender", "kleiderständer"}},
      {"bench", {"bench", "bank", "sitzbank"}},
  };
  return table;
}

}  // namespace

std::string furnitureCategoryFromName(const std::string& name) {
  const int row = matchName(name, synonyms().size(),
                            [](std::size_t i) -> const std::vector<const char*>& { return synonyms()[i].names; });
  if (row >= 0) return synonyms()[std::size_t(row)].category;
  // Exporters cut long names short with "..." (ArchiCAD: "Kuechenschra..."): the cut word is the
  // start of a name, taken when it is long enough (6 letters) to say which.
  const std::size_t dots = name.find("...");
  if (dots == std::string::npos) return "";
  const std::string head = foldName(name.substr(0, dots));
  const std::string cut = head.substr(head.find_last_of(' ') == std::string::npos ? 0 : head.find_last_of(' ') + 1);
  if (cut.size() < 6) return "";
  for (const Synonyms& s : synonyms())
    for (const char* n : s.names)
      if (std::string(n).rfind(cut, 0) == 0) return s.category;
  return "";
}

}  // namespace emnav::assets
