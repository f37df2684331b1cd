// Furniture models people made, from Sweet Home 3D's catalogs: the default catalog in Debian's
// sweethome3d jar and the libraries of sweethome3d-furniture (.sh3f zips). Each library's
// properties file (DefaultFurnitureCatalog.properties, PluginFurnitureCatalog.properties: Java
// properties, `key#N=value` per model) lists its models with their name, catalog category, OBJ
// entry, size and creator. A model is kept when its name (else its id) names one of emnav's
// furniture categories (furniture_categories.h, the table imports use too); doors, windows,
// staircases, people and vehicles are left out.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace emnav::assets {

struct CatalogLibrary {
  std::filesystem::path path;
  std::string name;     // "Sweet Home 3D default catalog", "Blend Swap CC-BY", ...
  std::string version;  // the library's own (the jar's: the package's)
  std::string license;  // as the library states it
  std::string hash;     // of the file (file_hash.h): a house furnished from it is the same everywhere
};

struct CatalogModel {
  int library = 0;                         // index into FurnitureCatalog::libraries
  std::string id, name;                    // as the catalog gives them
  std::string category;                    // emnav's ("bed", "sofa", ...)
  std::string entry;                       // the OBJ's zip entry
  float width = 0, depth = 0, height = 0;  // metres, as the catalog sizes the model
  std::array<float, 9> model_rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::string creator;
};

struct FurnitureCatalog {
  std::vector<CatalogLibrary> libraries;
  std::vector<CatalogModel> models;
  // Indices into `models` by emnav category, in catalog order.
  std::map<std::string, std::vector<int>> by_category;
  bool empty() const { return models.empty(); }
};

// The models of one properties file's text (`library` their library index); `where` names the
// file in errors. Throws emnav::Error for a model without a model entry or with a size that is
// not a positive number.
std::vector<CatalogModel> parseCatalogProperties(const std::string& text, int library, const std::string& where);

// The catalogs Debian installs: /usr/share/sweethome3d/sweethome3d.jar and
// /usr/share/sweethome3d/furniture/*.sh3f (EMNAV_FURNITURE_CATALOGS, when set: a
// colon-separated list of jars and .sh3f files instead). Missing files are skipped; an empty
// catalog when none is there. Throws emnav::Error naming the file for one that is corrupt.
std::vector<std::filesystem::path> defaultFurnitureLibraries();
FurnitureCatalog loadFurnitureCatalog(const std::vector<std::filesystem::path>& libraries);

// The one line that says what to install when there is no catalog.
const char* furnitureCatalogInstallHint();

}  // namespace emnav::assets
