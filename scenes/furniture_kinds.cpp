#include "scenes/furniture_kinds.h"

#include "assets/core/check.h"
#include "assets/furniture_categories.h"
#include "scenes/furniture_geometry.h"
#include "scenes/furniture_parts.h"

#include <algorithm>

namespace emnav::scenes {

using assets::Vec3;

// The draws a new item's variant, sizes and paints come from, in the order each kind's
// `draw` makes them (the order is part of every generated house: keep it).
class ItemDraws {
 public:
  ItemDraws(const FurnitureKind& kind, const FloorPlan& plan, const Room& room, const HouseStyle& style, Rng& rng,
            int variant)
      : rng(rng), room(room), style(style), wall_h(plan.wall_height), kind_(kind), asked_(variant) {}

  Rng& rng;
  const Room& room;
  const HouseStyle& style;
  const float wall_h;

  // The asked variant, or one of the kind's variants at random (no draw for a single one).
  int variant() {
    EMNAV_CHECK(asked_ < kind_.variants, std::string(kind_.name) + " has no variant " + std::to_string(asked_));
    return asked_ >= 0 ? asked_ : rng.uniformInt(0, kind_.variants - 1);
  }
  float rnd(float a, float b) { return rng.uniform(a, b); }
  void size(Item& it, float w0, float w1, float d0, float d1, float h0, float h1) {
    it.w = rnd(w0, w1), it.d = rnd(d0, d1), it.h = rnd(h0, h1);
  }
  // The house's wood (sometimes its dark wood), or with probability `painted` a paint.
  Paint woodOrPainted(double painted = 0.2) {
    const double u = rng.uniform();
    if (u < painted) {
      static const std::vector<std::string> p = {"white", "black", "grey", "white", "blue", "green"};
      return namedPaint(rng.pick(p), rng, 0.03f);
    }
    return u < painted + 0.15 ? style.wood_dark : style.wood;
  }
  // A paint of a colour name picked from `names`.
  Paint pickPaint(const std::vector<std::string>& names) { return namedPaint(rng.pick(names), rng); }
  // One of the house's three fabrics, the first most often.
  Paint fabric() {
    const int k = rng.weighted({3.0, 2.0, 1.0});
    return style.fabrics[std::size_t(k)];
  }

 private:
  const FurnitureKind& kind_;
  int asked_;
};

namespace {

// ---- Sizes and paints, one function per kind (the `draw` column) -----------------------

void drawBed(Item& it, ItemDraws& d) {
  const bool dbl = d.room.interior.width() > 2.9f && d.room.interior.height() > 2.9f && d.rng.chance(0.8);
  d.size(it, dbl ? 1.4f : 0.9f, dbl ? 1.8f : 1.05f, 2.0f, 2.15f, 0.9f, 1.2f);
  it.variant = d.variant(), it.main = d.woodOrPainted(0.25), it.second = d.fabric(), it.accent = d.fabric();
}
void drawNightstand(Item& it, ItemDraws& d) {
  d.size(it, 0.4f, 0.5f, 0.38f, 0.45f, 0.5f, 0.6f);
  it.variant = d.variant(), it.main = d.woodOrPainted();
}
void drawWardrobe(Item& it, ItemDraws& d) {
  d.size(it, 1.0f, 1.8f, 0.55f, 0.62f, 1.9f, std::min(2.2f, d.wall_h - 0.15f));
  it.variant = d.variant(), it.main = d.woodOrPainted(0.3);
}
void drawDresser(Item& it, ItemDraws& d) {
  d.size(it, 0.8f, 1.2f, 0.45f, 0.5f, 0.8f, 1.0f);
  it.variant = d.variant(), it.main = d.woodOrPainted(0.3);
}
void drawDesk(Item& it, ItemDraws& d) {
  d.size(it, 1.0f, 1.5f, 0.6f, 0.72f, 0.73f, 0.76f);
  it.variant = d.variant(), it.main = d.woodOrPainted(0.3),
  it.second = namedPaint(d.rng.chance(0.5) ? "black" : "grey", d.rng);
}
void drawChair(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.44f, 0.48f, 0.48f, 0.52f, 0.85f, 0.95f);
  it.main = d.rng.chance(0.6) ? d.woodOrPainted(0.3) : d.fabric();
  it.second = d.rng.chance(0.5) ? it.main : d.woodOrPainted(0.3);
}
void drawSofa(Item& it, ItemDraws& d) {
  d.size(it, 1.6f, 2.3f, 0.85f, 0.95f, 0.8f, 0.9f);
  it.variant = d.variant(), it.main = d.fabric(), it.second = namedPaint("black", d.rng), it.accent = d.fabric();
}
void drawArmchair(Item& it, ItemDraws& d) {
  d.size(it, 0.8f, 0.95f, 0.8f, 0.9f, 0.8f, 0.95f);
  it.variant = d.variant(), it.main = d.rng.chance(0.5) ? d.style.fabrics[0] : d.fabric(),
  it.second = namedPaint("black", d.rng);
}
void drawCoffeeTable(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.9f, 1.3f, 0.5f, 0.7f, 0.4f, 0.46f);
  if (it.variant == 1) it.d = it.w = d.rnd(0.7f, 0.9f);
  it.main = d.woodOrPainted(0.3), it.second = namedPaint("black", d.rng);
}
void drawDiningTable(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 1.2f, 1.8f, 0.8f, 1.0f, 0.74f, 0.77f);
  if (it.variant == 1) it.d = it.w = d.rnd(1.0f, 1.2f);
  it.main = d.woodOrPainted(0.25), it.second = d.woodOrPainted(0.5);
}
void drawSideTable(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  it.w = it.d = d.rnd(0.4f, 0.55f), it.h = d.rnd(0.5f, 0.62f);
  it.main = d.woodOrPainted(0.3), it.second = namedPaint("black", d.rng), it.accent = namedPaint("white", d.rng);
}
void drawTvStand(Item& it, ItemDraws& d) {
  d.size(it, 1.2f, 1.8f, 0.4f, 0.45f, 0.45f, 0.55f);
  it.variant = d.variant(), it.main = d.woodOrPainted(0.35);
}
void drawTv(Item& it, ItemDraws& d) {
  d.size(it, 0.9f, 1.4f, 0.22f, 0.24f, 0.6f, 0.85f);
  it.variant = d.variant(), it.main = namedPaint("black", d.rng);
}
void drawBookshelf(Item& it, ItemDraws& d) {
  d.size(it, 0.8f, 1.2f, 0.3f, 0.35f, 1.6f, std::min(2.0f, d.wall_h - 0.2f));
  it.variant = d.variant(), it.main = d.woodOrPainted(0.3);
}
void drawShelf(Item& it, ItemDraws& d) {
  d.size(it, 0.8f, 1.2f, 0.35f, 0.45f, 1.6f, std::min(2.0f, d.wall_h - 0.2f));
  it.variant = d.variant(), it.main = d.woodOrPainted(0.5),
  it.second = namedPaint(d.rng.chance(0.5) ? "grey" : "black", d.rng);
}
void drawCabinet(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  if (it.variant == 1)
    d.size(it, 0.6f, 1.0f, 0.33f, 0.36f, 0.65f, 0.75f);
  else
    d.size(it, 1.0f, 1.6f, 0.42f, 0.48f, 0.75f, 0.9f);
  it.main = d.woodOrPainted(0.35), it.second = namedPaint("black", d.rng);
}
void drawFridge(Item& it, ItemDraws& d) {  // the width picks the variant: side by side when wide
  d.size(it, 0.62f, 0.75f, 0.66f, 0.72f, 1.75f, 1.95f);
  it.variant = it.w > 0.72f ? 1 : 0, it.main = d.style.appliance;
  if (it.variant == 1) it.w = d.rnd(0.85f, 0.92f);
}
void drawStove(Item& it, ItemDraws& d) {
  d.size(it, 0.6f, 0.6f, 0.6f, 0.6f, 0.9f, 0.9f);
  it.variant = d.variant(), it.main = d.style.appliance;
}
void drawCounter(Item& it, ItemDraws& d) {
  it.w = d.rng.chance(0.5) ? 0.6f : 0.8f, it.d = 0.6f, it.h = 0.9f;
  it.variant = d.variant(), it.main = d.style.cabinet, it.second = d.style.counter_top;
}
void drawSink(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.5f, 0.7f, 0.45f, 0.5f, 0.82f, 0.88f);
  it.main = d.woodOrPainted(0.5);
}
void drawToilet(Item& it, ItemDraws& d) {
  it.w = 0.42f, it.d = d.rnd(0.66f, 0.72f), it.h = 0.8f;
  it.variant = d.variant(), it.main = kWhite, it.second = d.rng.chance(0.7) ? kWhite : namedPaint("black", d.rng);
}
void drawBathtub(Item& it, ItemDraws& d) {
  d.size(it, 1.5f, 1.75f, 0.7f, 0.8f, 0.52f, 0.58f);
  it.variant = d.variant(), it.main = kWhite;
}
void drawShower(Item& it, ItemDraws& d) {
  it.w = it.d = d.rnd(0.8f, 1.0f), it.h = 2.0f;
  it.variant = d.variant(), it.main = kWhite;
}
void drawLaundryMachine(Item& it, ItemDraws& d) {  // washing machine and dryer
  it.w = 0.6f, it.d = 0.6f, it.h = d.rnd(0.84f, 0.88f);
  it.variant = d.variant(), it.main = d.rng.chance(0.8) ? kWhite : d.style.appliance;
}
void drawPlant(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  it.w = it.d = d.rnd(0.4f, 0.6f), it.h = d.rnd(0.7f, 1.6f);
  static const std::vector<std::pair<const char*, Vec3>> greens = {
      {"green", {0.18f, 0.45f, 0.16f}}, {"green", {0.30f, 0.55f, 0.22f}}, {"green", {0.12f, 0.35f, 0.2f}}};
  const auto& g = greens[std::size_t(d.rng.uniformInt(0, 2))];
  it.main = Paint{g.first, g.second, -1, 1.0f};
  it.second = d.pickPaint({"orange", "white", "grey", "black", "brown"});  // the pot
}
void drawLamp(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  it.w = it.d = d.rnd(0.38f, 0.45f), it.h = d.rnd(1.4f, 1.7f);
  it.main = d.rng.chance(0.7) ? d.pickPaint({"white", "beige", "black", "white", "yellow"}) : d.fabric();  // the shade
  it.second = namedPaint(d.rng.chance(0.6) ? "black" : "grey", d.rng);
}
void drawRug(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 1.6f, 2.4f, 1.2f, 1.8f, 0.011f, 0.011f);
  if (it.variant == 1) it.d = it.w = d.rnd(1.4f, 2.0f);
  it.main = d.fabric(), it.second = d.rng.chance(0.5) ? namedPaint("beige", d.rng) : d.fabric();
}
void drawPainting(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.6f, 1.2f, 0.04f, 0.04f, 0.45f, 0.8f);
  it.z0 = d.rnd(1.25f, 1.45f);
  it.main = namedPaint(it.variant == 1 ? "blue" : d.rng.pick(furnitureColorNames()), d.rng);
  it.second = d.pickPaint({"black", "brown", "white", "yellow"});  // the frame
}
void drawMirror(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.45f, 0.7f, 0.03f, 0.03f, 0.6f, 0.9f);
  it.z0 = d.rnd(1.05f, 1.2f);
  it.main = d.pickPaint({"black", "brown", "white", "yellow", "grey"});  // the frame
}
void drawLaundryBasket(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  it.w = it.d = d.rnd(0.4f, 0.5f), it.h = d.rnd(0.5f, 0.6f);
  it.main = d.pickPaint({"beige", "white", "blue", "grey", "brown"}), it.second = namedPaint("black", d.rng);
}
void drawShoeRack(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.6f, 1.0f, 0.3f, 0.32f, 0.4f, 0.6f);
  it.main = d.woodOrPainted(0.4);
}
void drawCoatRack(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  if (it.variant == 1)
    d.size(it, 0.7f, 1.0f, 0.22f, 0.24f, 1.65f, 1.75f);
  else
    it.w = it.d = 0.45f, it.h = d.rnd(1.7f, 1.8f);
  it.main = d.woodOrPainted(0.4);
}
void drawBench(Item& it, ItemDraws& d) {
  it.variant = d.variant();
  d.size(it, 0.9f, 1.3f, 0.35f, 0.4f, 0.44f, 0.48f);
  it.main = d.woodOrPainted(0.3), it.second = d.fabric();
}

// ---- Presets: a kind with its variant pinned and its own sizes -------------------------

void drawOfficeChair(Item& it, ItemDraws& d) {
  it.variant = 2;
  d.size(it, 0.6f, 0.62f, 0.6f, 0.62f, 0.95f, 1.05f);
  it.main = d.rng.chance(0.5) ? namedPaint("black", d.rng) : d.fabric();
}
void drawWallCabinet(Item& it, ItemDraws& d) {
  it.variant = 1;
  d.size(it, 0.6f, 0.6f, 0.33f, 0.36f, 0.65f, 0.72f);
  it.main = d.style.cabinet;
}
void drawKitchenSink(Item& it, ItemDraws& d) {
  it.variant = 2;
  it.w = 0.8f, it.d = 0.6f, it.h = 0.9f;
  it.main = d.style.cabinet, it.second = d.style.counter_top;
}

struct FurniturePreset {
  const char* name;
  const char* kind;
  void (*draw)(Item& item, ItemDraws& draws);
};

const FurniturePreset* findPreset(const std::string& name) {
  static const FurniturePreset presets[] = {
      {"office chair", "chair", drawOfficeChair},
      {"wall cabinet", "cabinet", drawWallCabinet},
      {"kitchen sink", "sink", drawKitchenSink},
  };
  for (const FurniturePreset& p : presets)
    if (name == p.name) return &p;
  return nullptr;
}

// The rows must be the assets layer's first categories, in its order (the categories after them
// are ones only real homes have).
std::vector<FurnitureKind> checkedAgainstAssets(std::vector<FurnitureKind> kinds) {
  const auto& names = assets::furnitureCategoryNames();
  EMNAV_CHECK(kinds.size() <= names.size(),
              "the furniture kind table has more rows than assets::furnitureCategoryNames()");
  for (std::size_t i = 0; i < kinds.size(); ++i)
    EMNAV_CHECK(names[i] == kinds[i].name, "furniture kind " + std::to_string(i) + " is \"" + kinds[i].name +
                                               "\", assets::furnitureCategoryNames() has \"" + names[i] + "\"");
  return kinds;
}

}  // namespace

const std::vector<FurnitureKind>& furnitureKinds() {
  static const std::vector<FurnitureKind> kinds = checkedAgainstAssets({
      // name            variants fronted  sizes, paints       geometry
      {"bed", 3, false, drawBed, buildBed},
      {"nightstand", 2, true, drawNightstand, buildNightstand},
      {"wardrobe", 3, true, drawWardrobe, buildWardrobe},
      {"dresser", 3, true, drawDresser, buildDresser},
      {"desk", 3, true, drawDesk, buildDesk},
      {"chair", 2, false, drawChair, buildChair},
      {"sofa", 3, false, drawSofa, buildSofa},
      {"armchair", 3, false, drawArmchair, buildArmchair},
      {"coffee table", 3, false, drawCoffeeTable, buildCoffeeTable},
      {"tv", 1, false, drawTv, buildTv},
      {"tv stand", 2, true, drawTvStand, buildTvStand},
      {"bookshelf", 1, false, drawBookshelf, buildBookshelf},
      {"dining table", 3, false, drawDiningTable, buildDiningTable},
      {"fridge", 2, true, drawFridge, buildFridge},
      {"stove", 2, true, drawStove, buildStove},
      {"sink", 2, true, drawSink, buildSink},
      {"counter", 2, true, drawCounter, buildCounter},
      {"toilet", 2, false, drawToilet, buildToilet},
      {"bathtub", 2, false, drawBathtub, buildBathtub},
      {"shower", 1, false, drawShower, buildShower},
      {"washing machine", 2, true, drawLaundryMachine, buildWashingMachine},
      {"dryer", 2, true, drawLaundryMachine, buildDryer},
      {"plant", 3, false, drawPlant, buildPlant},
      {"lamp", 2, false, drawLamp, buildLamp},
      {"rug", 3, false, drawRug, buildRug},
      {"painting", 2, true, drawPainting, buildPainting},
      {"mirror", 1, true, drawMirror, buildMirror},
      {"cabinet", 3, true, drawCabinet, buildCabinet},
      {"side table", 2, false, drawSideTable, buildSideTable},
      {"shelf", 1, false, drawShelf, buildShelf},
      {"laundry basket", 1, false, drawLaundryBasket, buildLaundryBasket},
      {"shoe rack", 1, false, drawShoeRack, buildShoeRack},
      {"coat rack", 2, false, drawCoatRack, buildCoatRack},
      {"bench", 2, false, drawBench, buildBench},
  });
  return kinds;
}

const FurnitureKind& furnitureKind(const std::string& name) {
  const auto& kinds = furnitureKinds();
  const auto it = std::find_if(kinds.begin(), kinds.end(), [&](const FurnitureKind& k) { return name == k.name; });
  EMNAV_CHECK(it != kinds.end(), "unknown furniture kind \"" + name + "\"");
  return *it;
}

const std::vector<std::string>& furnitureCategories() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const FurnitureKind& k : furnitureKinds()) v.push_back(k.name);
    return v;
  }();
  return names;
}

Item makeItem(const std::string& name, const FloorPlan& plan, const Room& room, const HouseStyle& style, Rng& rng,
              int variant) {
  const FurniturePreset* preset = findPreset(name);
  const FurnitureKind& kind = furnitureKind(preset ? preset->kind : name);
  Item it;
  it.category = kind.name;
  it.room = room.index;
  it.seed = rng.next();
  it.accent = namedPaint("grey", rng, 0.02f);
  ItemDraws draws(kind, plan, room, style, rng, variant);
  (preset ? preset->draw : kind.draw)(it, draws);
  if (it.second.name.empty()) it.second = it.main;
  return it;
}

std::string buildItem(const Item& item, assets::SceneBuilder& b, int object, MaterialCache& materials) {
  const FurnitureKind& kind = furnitureKind(item.category);
  // Handles, knobs and doors stick out of the front by up to 4 cm: build the body that much
  // shallower, back still at the wall, so that the whole piece stays inside its footprint.
  Item g = item;
  const float m = kind.fronted ? std::min(0.04f, 0.3f * item.d) : 0.0f;
  g.d = item.d - m;
  g.footprint = footprintAt(item.footprint.center() - frontDir(item.quarter) * (0.5f * m), item.quarter, g.w, g.d);
  Parts p(g, b, object, materials);
  kind.build(g, p);
  return p.dominant();
}

}  // namespace emnav::scenes
