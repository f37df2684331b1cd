#include "assets/room_types.h"

#include <algorithm>
#include <cctype>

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

namespace {

// Lower case for ASCII and the German capitals (UTF-8 Ä Ö Ü); digits and punctuation other
// than '-' become spaces, runs of spaces one.
std::string fold(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == 0xC3 && i + 1 < s.size()) {
      const unsigned char d = static_cast<unsigned char>(s[i + 1]);
      out += char(c);
      out += char(d == 0x84 || d == 0x96 || d == 0x9C ? d + 0x20 : d);  // Ä Ö Ü -> ä ö ü
      ++i;
    } else if (std::isalpha(c) || c >= 0x80 || c == '-') {
      out += char(std::tolower(c));
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '-')) out.pop_back();
  return out;
}

std::vector<std::string> words(const std::string& folded) {
  std::vector<std::string> out;
  std::string w;
  for (char c : folded + " ") {
    if (c == ' ' || c == '-') {
      if (!w.empty()) out.push_back(w), w.clear();
    } else {
      w += c;
    }
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string roomLabelFromName(const std::string& name) {
  const std::string f = fold(name);
  if (f.empty()) return "";
  // 1. The whole name; 2. a word of it, or two adjacent words ("living room"); 3. the end of
  // a word (German compounds), the longest ending of at least 3 letters first.
  for (const RoomType& t : roomTypes())
    for (const char* n : t.names)
      if (f == n) return t.label;
  const std::vector<std::string> ws = words(f);
  std::vector<std::string> grams = ws;
  for (std::size_t i = 0; i + 1 < ws.size(); ++i) grams.push_back(ws[i] + " " + ws[i + 1]);
  std::sort(grams.begin(), grams.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& g : grams)
    for (const RoomType& t : roomTypes())
      for (const char* n : t.names)
        if (g == n) return t.label;
  const char* best = nullptr;
  std::size_t best_len = 0;
  for (const std::string& w : ws)
    for (const RoomType& t : roomTypes())
      for (const char* n : t.names) {
        const std::size_t len = std::char_traits<char>::length(n);
        if (len >= 3 && len > best_len && len < w.size() && endsWith(w, n)) best = t.label, best_len = len;
      }
  return best ? best : "";
}

const RoomType* roomTypeOfLabel(const std::string& label) {
  for (const RoomType& t : roomTypes())
    if (label == t.label) return &t;
  return nullptr;
}

}  // namespace emnav::assets
