// Furniture geometry: one builder per kind (the `build` column of the kind table in
// scenes/furniture_kinds.h), each emitting boxes and cylinders in the item's local frame
// (x across the front, y from the back at the wall to the front, z up; see Item). Detail
// draws (books on a shelf, clothes on a rack, blocks in an abstract painting) come from the
// item's own seed, so rebuilding an item gives the same triangles.
#pragma once

#include "scenes/furniture.h"

namespace emnav::scenes {

class Parts;

// Porcelain and enamel: toilets, bathtubs, showers and some white goods are this white in
// every house (make() paints them with it too).
extern const Paint kWhite;

void buildBed(const Item& it, Parts& p);
void buildNightstand(const Item& it, Parts& p);
void buildWardrobe(const Item& it, Parts& p);
void buildDresser(const Item& it, Parts& p);
void buildDesk(const Item& it, Parts& p);
void buildChair(const Item& it, Parts& p);
void buildSofa(const Item& it, Parts& p);
void buildArmchair(const Item& it, Parts& p);
void buildCoffeeTable(const Item& it, Parts& p);
void buildTv(const Item& it, Parts& p);
void buildTvStand(const Item& it, Parts& p);
void buildBookshelf(const Item& it, Parts& p);
void buildDiningTable(const Item& it, Parts& p);
void buildFridge(const Item& it, Parts& p);
void buildStove(const Item& it, Parts& p);
void buildSink(const Item& it, Parts& p);
void buildCounter(const Item& it, Parts& p);
void buildToilet(const Item& it, Parts& p);
void buildBathtub(const Item& it, Parts& p);
void buildShower(const Item& it, Parts& p);
void buildWashingMachine(const Item& it, Parts& p);
void buildDryer(const Item& it, Parts& p);
void buildPlant(const Item& it, Parts& p);
void buildLamp(const Item& it, Parts& p);
void buildRug(const Item& it, Parts& p);
void buildPainting(const Item& it, Parts& p);
void buildMirror(const Item& it, Parts& p);
void buildCabinet(const Item& it, Parts& p);
void buildSideTable(const Item& it, Parts& p);
void buildShelf(const Item& it, Parts& p);
void buildLaundryBasket(const Item& it, Parts& p);
void buildShoeRack(const Item& it, Parts& p);
void buildCoatRack(const Item& it, Parts& p);
void buildBench(const Item& it, Parts& p);

}  // namespace emnav::scenes
