#include "scenes/house_style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace emnav::scenes {
namespace {

using assets::Vec3;

struct Named {
  const char* name;
  Vec3 rgb;
};

// Wall paints: light, as real walls are.
const std::vector<Named>& wallColors() {
  static const std::vector<Named> v = {
      {"white", {0.93f, 0.93f, 0.91f}}, {"beige", {0.90f, 0.83f, 0.68f}},  {"grey", {0.70f, 0.71f, 0.73f}},
      {"blue", {0.60f, 0.73f, 0.88f}},  {"green", {0.66f, 0.80f, 0.62f}},  {"yellow", {0.95f, 0.87f, 0.55f}},
      {"pink", {0.93f, 0.70f, 0.73f}},  {"orange", {0.95f, 0.70f, 0.48f}}, {"purple", {0.73f, 0.64f, 0.85f}},
      {"brown", {0.62f, 0.48f, 0.36f}}, {"red", {0.80f, 0.40f, 0.37f}}};
  return v;
}

// Saturated colours for fabrics, painted furniture and details.
const std::vector<Named>& solidColors() {
  static const std::vector<Named> v = {
      {"red", {0.72f, 0.15f, 0.13f}},    {"blue", {0.17f, 0.30f, 0.65f}},   {"green", {0.20f, 0.50f, 0.25f}},
      {"grey", {0.46f, 0.46f, 0.48f}},   {"beige", {0.84f, 0.75f, 0.59f}},  {"yellow", {0.92f, 0.76f, 0.18f}},
      {"orange", {0.90f, 0.45f, 0.12f}}, {"purple", {0.46f, 0.24f, 0.58f}}, {"pink", {0.92f, 0.55f, 0.66f}},
      {"black", {0.11f, 0.11f, 0.12f}},  {"white", {0.92f, 0.92f, 0.90f}},  {"brown", {0.45f, 0.29f, 0.16f}}};
  return v;
}

const std::vector<Named>& woodColors() {
  static const std::vector<Named> v = {{"brown", {0.58f, 0.38f, 0.21f}},
                                       {"brown", {0.38f, 0.23f, 0.12f}},
                                       {"brown", {0.70f, 0.52f, 0.32f}},
                                       {"beige", {0.84f, 0.71f, 0.52f}}};
  return v;
}

Vec3 jittered(const Vec3& c, Rng& rng, float j) {
  Vec3 o = c;
  const float common = rng.uniform(-j, j);
  for (int k = 0; k < 3; ++k) o[k] = std::clamp(o[k] + common + rng.uniform(-0.3f * j, 0.3f * j), 0.02f, 0.98f);
  return o;
}

Paint fromNamed(const Named& n, Rng& rng, float j) { return Paint{n.name, jittered(n.rgb, rng, j), -1, 1.0f}; }

std::uint8_t u8(float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

assets::Texture makeTexture(const std::string& name, int size) {
  assets::Texture t;
  t.source = name;
  t.width = t.height = size;
  t.channels = 3;
  t.texels.assign(std::size_t(size) * size * 3, 0);
  return t;
}

void put(assets::Texture& t, int x, int y, const Vec3& c) {
  std::uint8_t* p = t.texels.data() + (std::size_t(y) * t.width + x) * 3;
  p[0] = u8(c.x()), p[1] = u8(c.y()), p[2] = u8(c.z());
}

// Planks along u; texture spans 1 m. Rows have their own tone and staggered end joints.
assets::Texture woodTexture(const Vec3& base, Rng& rng) {
  const int n = 128;
  auto t = makeTexture("procedural:wood", n);
  const int rows = rng.uniformInt(5, 8);
  std::vector<float> tone(static_cast<std::size_t>(rows)), phase(static_cast<std::size_t>(rows));
  std::vector<int> joint(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    tone[std::size_t(r)] = rng.uniform(0.85f, 1.12f);
    phase[std::size_t(r)] = rng.uniform(0.0f, 6.283f);
    joint[std::size_t(r)] = rng.uniformInt(0, n - 1);
  }
  for (int y = 0; y < n; ++y) {
    const int r = y * rows / n;
    const bool seam = (y * rows) % n < rows;  // first texel row of each plank
    for (int x = 0; x < n; ++x) {
      const float grain = 0.93f + 0.07f * std::sin(6.283f * 3.0f * float(x) / n + phase[std::size_t(r)] +
                                                   0.6f * std::sin(float(y) * 0.9f));
      float f = tone[std::size_t(r)] * grain * rng.uniform(0.97f, 1.03f);
      if (seam || x == joint[std::size_t(r)]) f *= 0.6f;
      put(t, x, y, base * f);
    }
  }
  return t;
}

// Square tiles with grout; the texture holds 2x2 tiles, optionally checkered.
assets::Texture tileTexture(const Vec3& a, const Vec3& b, bool checker, Rng& rng) {
  const int n = 128, half = n / 2, grout = 3;
  auto t = makeTexture("procedural:tile", n);
  const Vec3 grout_c(0.78f, 0.78f, 0.76f);
  float tone[4];
  for (float& v : tone) v = rng.uniform(0.95f, 1.05f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int tx = x / half, ty = y / half;
      const bool g = (x % half) < grout || (y % half) < grout;
      const Vec3 c = (checker && ((tx + ty) & 1)) ? b : a;
      put(t, x, y, g ? grout_c : Vec3(c * tone[ty * 2 + tx] * rng.uniform(0.98f, 1.02f)));
    }
  return t;
}

// Carpet: fine noise around the base colour; spans 1 m.
assets::Texture carpetTexture(const Vec3& base, Rng& rng) {
  const int n = 64;
  auto t = makeTexture("procedural:carpet", n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) put(t, x, y, base * rng.uniform(0.88f, 1.08f));
  return t;
}

}  // namespace

const Paint& HouseStyle::floorPaint(FloorKind k) const {
  return k == FloorKind::kWood ? wood_floor : k == FloorKind::kTile ? tile_floor : carpet_floor;
}

const std::vector<std::string>& furnitureColorNames() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> o;
    for (const auto& n : solidColors()) o.push_back(n.name);
    return o;
  }();
  return v;
}

Paint namedPaint(const std::string& name, Rng& rng, float jitter) {
  for (const auto& n : solidColors())
    if (name == n.name) return fromNamed(n, rng, jitter);
  return fromNamed(solidColors().front(), rng, jitter);
}

namespace {

// Pale wall paints (the "homes" palette): whites, neutrals and tints, each a named colour.
const std::vector<Named>& whiteWalls() {
  static const std::vector<Named> v = {
      {"white", {0.93f, 0.93f, 0.91f}}, {"white", {0.92f, 0.90f, 0.84f}}, {"white", {0.89f, 0.90f, 0.91f}}};
  return v;
}
const std::vector<Named>& paleWalls() {
  static const std::vector<Named> v = {{"grey", {0.80f, 0.80f, 0.80f}},   {"beige", {0.90f, 0.85f, 0.74f}},
                                       {"blue", {0.79f, 0.85f, 0.91f}},   {"green", {0.81f, 0.88f, 0.79f}},
                                       {"yellow", {0.95f, 0.91f, 0.75f}}, {"pink", {0.94f, 0.84f, 0.83f}}};
  return v;
}

// The "homes" palette's base and accents (see house_style.h).
void homesWalls(HouseStyle& s, Rng& rng) {
  const int kind = rng.weighted({0.6, 0.35, 0.05});  // white, pale, a full colour
  const auto& pale = paleWalls();
  auto draw = [&](const std::vector<Named>& from) {
    return fromNamed(from[std::size_t(rng.uniformInt(0, int(from.size()) - 1))], rng, 0.015f);
  };
  s.wall_base = kind == 0 ? draw(whiteWalls()) : kind == 1 ? draw(pale) : draw(wallColors());
  s.wall_accent1 = draw(pale);
  s.wall_accent2 = kind == 0 ? draw(whiteWalls()) : draw(pale);
}

// The "saturated" palette's base and accents (the houses before there was a choice).
void saturatedWalls(HouseStyle& s, Rng& rng) {
  const auto& walls = wallColors();
  // White-ish walls are the most common; accents differ from the base.
  std::vector<double> w(walls.size(), 1.0);
  w[0] = 3.0, w[1] = 2.0, w[2] = 1.5;
  const int base = rng.weighted(w);
  int a1 = rng.uniformInt(0, int(walls.size()) - 1);
  if (a1 == base) a1 = (a1 + 3) % int(walls.size());
  int a2 = rng.uniformInt(0, int(walls.size()) - 1);
  if (a2 == base || a2 == a1) a2 = (a2 + 5) % int(walls.size());
  s.wall_base = fromNamed(walls[std::size_t(base)], rng, 0.03f);
  s.wall_accent1 = fromNamed(walls[std::size_t(a1)], rng, 0.03f);
  s.wall_accent2 = fromNamed(walls[std::size_t(a2)], rng, 0.03f);
}

}  // namespace

const std::vector<std::string>& wallPaletteNames() {
  static const std::vector<std::string> v = {"saturated", "homes"};
  return v;
}

void paintWalls(HouseStyle& style, const std::string& palette, Rng& rng) {
  if (palette == "homes") homesWalls(style, rng);
}

HouseStyle makeHouseStyle(Rng& rng) {
  HouseStyle s;
  saturatedWalls(s, rng);
  s.ceiling = Paint{"white", Vec3::Constant(rng.uniform(0.88f, 0.96f)), -1, 1.0f};

  const auto& woods = woodColors();
  const Named& floor_wood = woods[std::size_t(rng.uniformInt(0, int(woods.size()) - 1))];
  s.textures.push_back(woodTexture(jittered(floor_wood.rgb, rng, 0.04f), rng));
  s.wood_floor = Paint{floor_wood.name, Vec3::Ones(), 0, 1.0f};

  static const std::vector<Named> tiles = {{"white", {0.90f, 0.90f, 0.88f}}, {"grey", {0.55f, 0.56f, 0.58f}},
                                           {"beige", {0.82f, 0.74f, 0.60f}}, {"blue", {0.45f, 0.60f, 0.78f}},
                                           {"green", {0.50f, 0.66f, 0.55f}}, {"black", {0.15f, 0.15f, 0.16f}},
                                           {"brown", {0.55f, 0.35f, 0.24f}}};
  const Named& tile = tiles[std::size_t(rng.uniformInt(0, int(tiles.size()) - 1))];
  const bool checker = rng.chance(0.25);
  const Vec3 tile_b = tile.name == std::string("black") ? Vec3(0.9f, 0.9f, 0.88f) : Vec3(0.15f, 0.15f, 0.16f);
  s.textures.push_back(tileTexture(jittered(tile.rgb, rng, 0.03f), tile_b, checker, rng));
  s.tile_floor = Paint{tile.name, Vec3::Ones(), 1, 2.0f * rng.uniform(0.3f, 0.6f)};

  static const std::vector<Named> carpets = {{"beige", {0.78f, 0.70f, 0.56f}}, {"grey", {0.52f, 0.52f, 0.54f}},
                                             {"blue", {0.32f, 0.42f, 0.62f}},  {"green", {0.40f, 0.52f, 0.38f}},
                                             {"red", {0.58f, 0.22f, 0.22f}},   {"brown", {0.45f, 0.33f, 0.24f}},
                                             {"pink", {0.82f, 0.60f, 0.64f}}};
  const Named& carpet = carpets[std::size_t(rng.uniformInt(0, int(carpets.size()) - 1))];
  s.textures.push_back(carpetTexture(jittered(carpet.rgb, rng, 0.04f), rng));
  s.carpet_floor = Paint{carpet.name, Vec3::Ones(), 2, 1.0f};
  s.carpet_bedrooms = rng.chance(0.6);
  s.tile_living = rng.chance(0.2);

  const Named& fw = woods[std::size_t(rng.uniformInt(0, int(woods.size()) - 1))];
  s.wood = fromNamed(fw, rng, 0.04f);
  s.wood_dark = Paint{"brown", jittered(woods[1].rgb, rng, 0.03f), -1, 1.0f};
  const auto& solid = solidColors();
  std::vector<int> order;
  for (int i = 0; i < int(solid.size()); ++i) order.push_back(i);
  rng.shuffle(order);
  for (int i = 0; i < 3; ++i) s.fabrics.push_back(fromNamed(solid[std::size_t(order[std::size_t(i)])], rng, 0.04f));
  static const std::vector<Named> appliances = {
      {"white", {0.92f, 0.92f, 0.92f}}, {"grey", {0.64f, 0.65f, 0.67f}}, {"black", {0.14f, 0.14f, 0.15f}}};
  s.appliance = fromNamed(appliances[std::size_t(rng.weighted({3.0, 2.0, 1.0}))], rng, 0.02f);
  static const std::vector<Named> tops = {{"grey", {0.40f, 0.40f, 0.42f}},
                                          {"white", {0.90f, 0.90f, 0.88f}},
                                          {"black", {0.12f, 0.12f, 0.13f}},
                                          {"beige", {0.80f, 0.72f, 0.58f}}};
  s.counter_top = fromNamed(tops[std::size_t(rng.uniformInt(0, int(tops.size()) - 1))], rng, 0.02f);
  static const std::vector<std::string> cabinets = {"white", "grey", "blue", "green", "black", "beige"};
  s.cabinet = rng.chance(0.4) ? s.wood : namedPaint(cabinets[std::size_t(rng.uniformInt(0, 5))], rng, 0.03f);
  return s;
}

void assignRoomPaints(HouseStyle& s, const FloorPlan& plan, Rng& rng) {
  s.room_walls.clear();
  s.room_floors.clear();
  for (const auto& r : plan.rooms) {
    const double u = rng.uniform();
    s.room_walls.push_back(u < 0.55 ? s.wall_base : u < 0.8 ? s.wall_accent1 : s.wall_accent2);
    FloorKind f = FloorKind::kWood;
    switch (r.type) {
      case RoomType::kKitchen:
      case RoomType::kBathroom:
      case RoomType::kToilet:
      case RoomType::kLaundryRoom:
      case RoomType::kTerrace:
      case RoomType::kBalcony: f = FloorKind::kTile; break;
      case RoomType::kEntryway: f = s.tile_living ? FloorKind::kTile : FloorKind::kWood; break;
      case RoomType::kBedroom:
      case RoomType::kOffice:
      case RoomType::kCloset: f = s.carpet_bedrooms ? FloorKind::kCarpet : FloorKind::kWood; break;
      default: f = s.tile_living ? FloorKind::kTile : FloorKind::kWood; break;
    }
    s.room_floors.push_back(f);
  }
}

int MaterialCache::get(const Paint& p) {
  char key[96];
  std::snprintf(key, sizeof key, "%s_%02x%02x%02x_t%d", p.name.c_str(), u8(p.rgb.x()), u8(p.rgb.y()), u8(p.rgb.z()),
                p.texture);
  auto it = materials_.find(key);
  if (it != materials_.end()) return it->second;
  int tex = -1;
  if (p.texture >= 0) {
    auto t = textures_.find(p.texture);
    if (t == textures_.end())
      t = textures_.emplace(p.texture, b_.addTexture(style_.textures[std::size_t(p.texture)])).first;
    tex = t->second;
  }
  const int m = b_.addMaterial(key, p.rgb, tex);
  materials_.emplace(key, m);
  return m;
}

}  // namespace emnav::scenes
