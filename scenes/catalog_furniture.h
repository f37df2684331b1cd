// Generated houses furnished with models people made (assets/furniture_catalog.h): each placed
// item (furniture.h: its category, box and facing, chosen by the placement rules) gets a
// catalog model of its category whose proportions fit its box, scaled into it and turned to
// face the room, instead of its procedural geometry; an item no model fits keeps that.
// Collision and placement still use the item's box, which the model fills.
#pragma once

#include "assets/furniture_catalog.h"
#include "assets/scene.h"
#include "scenes/furniture.h"
#include "scenes/rng.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace emnav::assets {
class SceneBuilder;
class ZipArchive;
class ZipModels;
}  // namespace emnav::assets

namespace emnav::scenes {

// A model's proportions may differ from the item's box by at most this factor along each axis
// (the model is stretched to the box): more, and a bed looks like a bench.
constexpr float kModelStretchMax = 1.35f;
// Models with more triangles than this are passed over (the catalogs' largest, a few hundred
// thousand, would make every house a slow render); a house stops taking models past the second.
constexpr std::size_t kModelTrianglesMax = 20000;
constexpr std::size_t kHouseModelTrianglesMax = 300000;
// Texture maps are halved until no side is longer (file size: see catalog_furniture.cpp).
constexpr int kModelTextureMax = 128;

// The loaded catalog, shared read-only by every house generated from it (thread-safe).
class CatalogFurniture {
 public:
  // Opens the libraries; throws emnav::Error with furnitureCatalogInstallHint() when the
  // catalog is empty.
  explicit CatalogFurniture(assets::FurnitureCatalog catalog);
  ~CatalogFurniture();
  const assets::FurnitureCatalog& catalog() const { return catalog_; }

  // The models of the item's category that fit its box, in catalog order.
  std::vector<int> fitting(const Item& it) const;
  // The model's mesh with its materials named by colour ("brown_<material>", as
  // house_generator names the colours it sees), and the colour covering most of its surface;
  // scene null when the model cannot be read or is too heavy.
  struct Mesh {
    std::shared_ptr<const assets::Scene> scene;
    std::string color;
  };
  Mesh mesh(int model) const;
  // The model's transform into the item's box, facing the item's front.
  Eigen::Affine3f placement(int model, const assets::Scene& mesh, const Item& it) const;

 private:
  assets::FurnitureCatalog catalog_;
  std::vector<std::unique_ptr<assets::ZipArchive>> zips_;
  std::unique_ptr<assets::ZipModels> models_;
  mutable std::mutex mu_;
  mutable std::map<int, Mesh> named_;
};

// Which model each item of a house gets: one per category and house where it fits (a house's
// chairs match), else another that fits; -1 for none. Draws from its own rng, so that the
// rest of the house is the same with or without the catalog.
class HouseModelChooser {
 public:
  HouseModelChooser(const CatalogFurniture& cat, Rng rng) : cat_(cat), rng_(rng) {}
  int choose(const Item& it);

 private:
  const CatalogFurniture& cat_;
  Rng rng_;
  std::map<std::string, int> house_pick_;
};

// The colour name (house_style.h's furniture colours) nearest to an sRGB colour.
std::string nearestColorName(const assets::Vec3& rgb);

}  // namespace emnav::scenes
