#include "assets/furniture_categories.h"

#include "assets/name_match.h"

namespace emnav::assets {

const std::vector<std::string>& furnitureCategoryNames() {
  static const std::vector<std::string> v = {"bed",
                                             "nightstand",
                                             "wardrobe",
                                             "dresser",
                                             "desk",
                                             "chair",
                                             "sofa",
                                             "armchair",
                                             "coffee table",
                                             "tv",
                                             "tv stand",
                                             "bookshelf",
                                             "dining table",
                                             "fridge",
                                             "stove",
                                             "sink",
                                             "counter",
                                             "toilet",
                                             "bathtub",
                                             "shower",
                                             "washing machine",
                                             "dryer",
                                             "plant",
                                             "lamp",
                                             "rug",
                                             "painting",
                                             "mirror",
                                             "cabinet",
                                             "side table",
                                             "shelf",
                                             "laundry basket",
                                             "shoe rack",
                                             "coat rack",
                                             "bench"};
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
      {"sink", {"sink", "washbasin", "basin", "waschbecken", "spuele", "spüle", "waschtisch"}},
      {"counter", {"counter", "worktop", "kitchen counter", "arbeitsplatte", "kuechenzeile", "küchenzeile"}},
      {"toilet", {"toilet", "wc", "lavatory", "toilette", "klosett"}},
      {"bathtub", {"bathtub", "bath tub", "tub", "badewanne", "wanne"}},
      {"shower", {"shower", "shower tray", "dusche", "duschwanne", "duschtasse"}},
      {"washing machine", {"washing machine", "washer", "waschmaschine"}},
      {"dryer", {"dryer", "tumble dryer", "trockner", "waeschetrockner", "wäschetrockner"}},
      {"plant", {"plant", "pflanze", "zimmerpflanze", "blumentopf"}},
      {"lamp", {"lamp", "floor lamp", "light", "lampe", "stehlampe", "leuchte"}},
      {"rug", {"rug", "carpet", "teppich"}},
      {"painting", {"painting", "picture", "poster", "bild", "gemaelde", "gemälde"}},
      {"mirror", {"mirror", "spiegel"}},
      {"cabinet",
       {"cabinet", "cupboard", "kitchen cabinet", "kuechenschrank", "küchenschrank", "haengeschrank", "hängeschrank",
        "unterschrank", "sideboard"}},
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
  // "Kuechenschra..." (a name cut short by its exporter) matches nothing: a generic object.
  const int row = matchName(name, synonyms().size(),
                            [](std::size_t i) -> const std::vector<const char*>& { return synonyms()[i].names; });
  return row < 0 ? "" : synonyms()[std::size_t(row)].category;
}

}  // namespace emnav::assets
