#include "scenes/catalog_furniture.h"

#include "assets/core/error.h"
#include "assets/zip_archive.h"
#include "assets/zip_models.h"
#include "scenes/house_style.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace emnav::scenes {
namespace {

float triangleArea(const assets::Scene& s, std::size_t t) {
  const auto& tri = s.triangles[t];
  return 0.5f * (s.positions[std::size_t(tri[1])] - s.positions[std::size_t(tri[0])])
                    .cross(s.positions[std::size_t(tri[2])] - s.positions[std::size_t(tri[0])])
                    .norm();
}

// The colour a material's name says, for the default catalog's OBJ files, which name
// materials ("brown", "dkblue", "flltgrey", "redwood") that their loader knew built in and ship
// no material library: assimp gives them all its 0.6 grey. Colour words, then "dk"/"dark" and
// "lt"/"light"/"fl" (pale) shades; false when the name says no colour.
bool colorFromName(std::string name, assets::Vec3& out) {
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  struct Word {
    const char* word;
    assets::Vec3 rgb;
  };
  // Longer words first, so that "redwood" is wood before it is red.
  static const Word words[] = {
      {"redwood", {0.50f, 0.25f, 0.15f}}, {"wood", {0.55f, 0.38f, 0.22f}},   {"walnut", {0.40f, 0.26f, 0.15f}},
      {"oak", {0.70f, 0.55f, 0.35f}},     {"brown", {0.45f, 0.29f, 0.16f}},  {"tan", {0.70f, 0.52f, 0.32f}},
      {"beige", {0.84f, 0.75f, 0.59f}},   {"cream", {0.93f, 0.88f, 0.72f}},  {"ivory", {0.93f, 0.90f, 0.78f}},
      {"bone", {0.88f, 0.82f, 0.66f}},    {"flesh", {0.88f, 0.68f, 0.56f}},  {"skin", {0.88f, 0.68f, 0.56f}},
      {"white", {0.92f, 0.92f, 0.90f}},   {"black", {0.11f, 0.11f, 0.12f}},  {"grey", {0.50f, 0.50f, 0.52f}},
      {"gray", {0.50f, 0.50f, 0.52f}},    {"silver", {0.75f, 0.75f, 0.77f}}, {"chrome", {0.75f, 0.75f, 0.77f}},
      {"steel", {0.60f, 0.61f, 0.63f}},   {"metal", {0.60f, 0.61f, 0.63f}},  {"gold", {0.83f, 0.67f, 0.25f}},
      {"brass", {0.78f, 0.65f, 0.30f}},   {"teal", {0.10f, 0.50f, 0.50f}},   {"blue", {0.17f, 0.30f, 0.65f}},
      {"green", {0.20f, 0.50f, 0.25f}},   {"olive", {0.45f, 0.45f, 0.20f}},  {"yellow", {0.92f, 0.76f, 0.18f}},
      {"orange", {0.90f, 0.45f, 0.12f}},  {"purple", {0.46f, 0.24f, 0.58f}}, {"violet", {0.50f, 0.30f, 0.65f}},
      {"pink", {0.92f, 0.55f, 0.66f}},    {"red", {0.72f, 0.15f, 0.13f}},    {"glass", {0.70f, 0.78f, 0.80f}}};
  for (const Word& w : words) {
    const std::size_t at = name.find(w.word);
    if (at == std::string::npos) continue;
    const std::string before = name.substr(0, at);
    out = w.rgb;
    if (before.find("dk") != std::string::npos || before.find("dark") != std::string::npos) out *= 0.5f;
    if (before.find("lt") != std::string::npos || before.find("light") != std::string::npos ||
        before.find("fl") != std::string::npos || before.find("pale") != std::string::npos)
      out = 0.5f * (out + assets::Vec3::Constant(0.95f));
    return true;
  }
  return false;
}

// The texture halved (2x2 means) until neither side exceeds kModelTextureMax: the views are
// 64x48 pixels, and the catalogs' 1024-pixel maps made a house's file 6x larger.
void shrink(assets::Texture& t) {
  while (t.width > kModelTextureMax || t.height > kModelTextureMax) {
    const int w = std::max(1, t.width / 2), h = std::max(1, t.height / 2), ch = t.channels;
    std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * std::size_t(ch));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < ch; ++c) {
          int sum = 0, n = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(t.width - 1, 2 * x + dx), sy = std::min(t.height - 1, 2 * y + dy);
              sum += t.texels[(std::size_t(sy) * std::size_t(t.width) + std::size_t(sx)) * std::size_t(ch) +
                              std::size_t(c)];
              ++n;
            }
          out[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(ch) + std::size_t(c)] =
              std::uint8_t((sum + n / 2) / n);
        }
    t.width = w, t.height = h, t.texels = std::move(out);
  }
}

// A material's colour as it renders: its diffuse times its texture's mean.
assets::Vec3 materialColor(const assets::Scene& s, const assets::Material& m) {
  assets::Vec3 c = m.diffuse;
  if (m.texture >= 0 && std::size_t(m.texture) < s.textures.size()) {
    const assets::Texture& t = s.textures[std::size_t(m.texture)];
    assets::Vec3 sum = assets::Vec3::Zero();
    const std::size_t n = std::size_t(t.width) * std::size_t(t.height);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) sum[k] += float(t.texels[i * std::size_t(t.channels) + std::size_t(k)]) / 255.0f;
    if (n > 0) c = c.cwiseProduct(sum / float(n));
  }
  return c;
}

}  // namespace

std::string nearestColorName(const assets::Vec3& rgb) {
  Rng rng(0);
  std::string best;
  float bd = 1e30f;
  for (const std::string& name : furnitureColorNames()) {
    const assets::Vec3 c = namedPaint(name, rng, 0.0f).rgb;
    // Weighted as the eye weighs the channels (a cheap stand-in for a perceptual distance).
    const assets::Vec3 d = c - rgb;
    const float dd = 0.3f * d.x() * d.x() + 0.59f * d.y() * d.y() + 0.11f * d.z() * d.z();
    if (dd < bd) bd = dd, best = name;
  }
  return best;
}

CatalogFurniture::CatalogFurniture(assets::FurnitureCatalog catalog) : catalog_(std::move(catalog)) {
  if (catalog_.empty()) throw Error("--furniture catalog", assets::furnitureCatalogInstallHint());
  std::vector<const assets::ZipArchive*> archives;
  for (const auto& lib : catalog_.libraries) {
    zips_.push_back(std::make_unique<assets::ZipArchive>(lib.path));
    archives.push_back(zips_.back().get());
  }
  models_ = std::make_unique<assets::ZipModels>(archives);
}

CatalogFurniture::~CatalogFurniture() = default;

std::vector<int> CatalogFurniture::fitting(const Item& it) const {
  std::vector<int> out;
  auto c = catalog_.by_category.find(it.category);
  if (c == catalog_.by_category.end()) return out;
  auto fits = [](float want, float have) { return want <= have * kModelStretchMax && have <= want * kModelStretchMax; };
  for (int m : c->second) {
    const assets::CatalogModel& cm = catalog_.models[std::size_t(m)];
    if (fits(it.w, cm.width) && fits(it.d, cm.depth) && fits(it.h, cm.height)) out.push_back(m);
  }
  return out;
}

CatalogFurniture::Mesh CatalogFurniture::mesh(int model) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = named_.find(model);
  if (it != named_.end()) return it->second;
  Mesh out;
  std::string why;
  const auto raw = models_->get(catalog_.models[std::size_t(model)].entry, why);
  if (raw && !raw->triangles.empty() && raw->triangles.size() <= kModelTrianglesMax) {
    auto named = std::make_shared<assets::Scene>(*raw);
    for (auto& t : named->textures) shrink(t);
    std::vector<float> area(named->materials.size(), 0.0f);
    for (std::size_t t = 0; t < named->triangles.size(); ++t) {
      const int m = named->triangle_material[t];
      if (m >= 0 && std::size_t(m) < area.size()) area[std::size_t(m)] += triangleArea(*named, t);
    }
    float best = -1;
    for (auto& mat : named->materials) {
      assets::Vec3 c;
      const bool untouched = mat.texture < 0 && (mat.diffuse - assets::Vec3::Constant(0.6f)).norm() < 1e-4f;
      if (untouched && colorFromName(mat.name, c)) mat.diffuse = c;
    }
    for (std::size_t m = 0; m < named->materials.size(); ++m) {
      const std::string color = nearestColorName(materialColor(*named, named->materials[m]));
      named->materials[m].name = color + "_" + named->materials[m].name;
      if (area[m] > best) best = area[m], out.color = color;
    }
    out.scene = named;
  }
  named_[model] = out;
  return out;
}

Eigen::Affine3f CatalogFurniture::placement(int model, const assets::Scene& mesh, const Item& it) const {
  // Sweet Home 3D's model frame: x across the front, y up, z towards the viewer (its front).
  const Eigen::Affine3f fit =
      assets::fitModelToBox(mesh, catalog_.models[std::size_t(model)].model_rotation, assets::Vec3(it.w, it.h, it.d));
  // Into emnav's frame (x, -z, y): the model's front then faces -y; turned to the item's front.
  Eigen::Matrix3f axes;
  axes << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Vec2 f = frontDir(it.quarter);
  const float turn = std::atan2(f.y(), f.x()) + float(M_PI) / 2;
  const Vec2 c = it.footprint.center();
  return Eigen::Translation3f(c.x(), c.y(), it.z0) * Eigen::AngleAxisf(turn, assets::Vec3::UnitZ()) *
         Eigen::Affine3f(axes) * fit;
}

int HouseModelChooser::choose(const Item& it) {
  const std::vector<int> fit = cat_.fitting(it);
  if (fit.empty()) return -1;
  auto usable = [&](int m) { return cat_.mesh(m).scene != nullptr; };
  auto picked = house_pick_.find(it.category);
  if (picked != house_pick_.end() && std::find(fit.begin(), fit.end(), picked->second) != fit.end())
    return picked->second;
  // A fresh draw among the fitting models, passing over unreadable ones in a drawn order.
  std::vector<int> order = fit;
  rng_.shuffle(order);
  for (int m : order)
    if (usable(m)) {
      if (picked == house_pick_.end()) house_pick_[it.category] = m;
      return m;
    }
  return -1;
}

}  // namespace emnav::scenes
