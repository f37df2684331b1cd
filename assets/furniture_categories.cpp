#include "assets/furniture_categories.h"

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

}  // namespace emnav::assets
