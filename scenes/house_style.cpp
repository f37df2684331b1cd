#include "scenes/house_style.h"

#include <algorithm>
#include <array>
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

// Square tiles with grout lines, per_side x per_side to the texture, optionally checkered (a, b),
// each tile's tone drawn within 1 +- tone_j, and each texel's within 2 % when texel_noise.
struct TileGrid {
  const char* name;
  int per_side, grout;
  Vec3 grout_rgb;
  float tone_j;
  bool texel_noise;
};
assets::Texture tileTexture(const TileGrid& g, const Vec3& a, const Vec3& b, bool checker, Rng& rng) {
  const int n = 128, cell = n / g.per_side;
  auto t = makeTexture(g.name, n);
  std::vector<float> tone(std::size_t(g.per_side * g.per_side));
  for (float& v : tone) v = rng.uniform(1 - g.tone_j, 1 + g.tone_j);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int tx = x / cell, ty = y / cell;
      const Vec3 c = (checker && ((tx + ty) & 1)) ? b : a;
      if (x % cell < g.grout || y % cell < g.grout)
        put(t, x, y, g.grout_rgb);
      else
        put(t, x, y, c * tone[std::size_t(ty * g.per_side + tx)] * (g.texel_noise ? rng.uniform(0.98f, 1.02f) : 1.0f));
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

// Wallpaper, 128 texels over 0.64 m: vertical stripes of two widths, or a small motif (a
// diamond lattice) on the ground colour. Tileable: whole stripes and motifs per repeat.
assets::Texture wallpaperTexture(const Vec3& ground, const Vec3& figure, bool stripes, Rng& rng) {
  const int n = 128;
  auto t = makeTexture("procedural:wallpaper", n);
  const int period = stripes ? 32 * rng.uniformInt(1, 2) : 32;  // texels: 4 or 2 repeats
  const int band = std::max(2, int(float(period) * rng.uniform(0.15f, 0.5f)));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      bool on = false;
      if (stripes) {
        on = x % period < band;
      } else {  // a diamond in every 32-texel cell
        const int cx = (x % 32) - 16, cy = (y % 32) - 16;
        on = std::abs(cx) + std::abs(cy) < band / 2 + 2;
      }
      put(t, x, y, (on ? figure : ground) * rng.uniform(0.98f, 1.01f));
    }
  return t;
}

}  // namespace

const char* wallFinishName(WallFinish f) {
  return f == WallFinish::kWallpaper ? "wallpaper" : f == WallFinish::kTiles ? "tiles" : "paint";
}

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
  static const std::vector<std::string> v = {"saturated", "homes", "textured"};
  return v;
}

void paintWalls(HouseStyle& style, const std::string& palette, Rng& rng) {
  if (palette != "homes" && palette != "textured") return;
  homesWalls(style, rng);
  if (palette != "textured") return;
  // A wallpaper: a pale ground and a figure a shade darker, or in a second pale tint.
  const auto& pale = paleWalls();
  const Named& ground = rng.chance(0.5) ? whiteWalls()[std::size_t(rng.uniformInt(0, 2))]
                                        : pale[std::size_t(rng.uniformInt(0, int(pale.size()) - 1))];
  const Vec3 g = jittered(ground.rgb, rng, 0.02f);
  const Vec3 f = rng.chance(0.5) ? Vec3(g * rng.uniform(0.78f, 0.9f))
                                 : jittered(pale[std::size_t(rng.uniformInt(0, int(pale.size()) - 1))].rgb, rng, 0.02f);
  style.textures.push_back(wallpaperTexture(g, f, rng.chance(0.5), rng));
  style.wallpaper = Paint{ground.name, Vec3::Ones(), int(style.textures.size()) - 1, 0.64f};
  // Wall tiles: white in most bathrooms, else a pale glaze; 10, 15 or 20 cm squares.
  static const std::vector<Named> glazes = {{"white", {0.93f, 0.93f, 0.92f}},
                                            {"blue", {0.70f, 0.80f, 0.88f}},
                                            {"green", {0.72f, 0.84f, 0.76f}},
                                            {"beige", {0.88f, 0.82f, 0.70f}},
                                            {"grey", {0.74f, 0.75f, 0.76f}}};
  const Named& glaze = glazes[std::size_t(rng.weighted({6.0, 1.0, 1.0, 1.0, 1.0}))];
  const Vec3 glaze_rgb = jittered(glaze.rgb, rng, 0.015f);
  style.textures.push_back(tileTexture({"procedural:wall_tiles", 4, 2, Vec3(0.80f, 0.80f, 0.78f), 0.03f, false},
                                       glaze_rgb, glaze_rgb, false, rng));
  const float tile = std::array<float, 3>{0.1f, 0.15f, 0.2f}[std::size_t(rng.uniformInt(0, 2))];
  style.wall_tiles = Paint{glaze.name, Vec3::Ones(), int(style.textures.size()) - 1, 4 * tile};
  // Tiled to a course (1.2, 1.5 or 2.1 m) or to the ceiling.
  style.tile_height = std::array<float, 4>{1.2f, 1.5f, 2.1f, 100.0f}[std::size_t(rng.weighted({1.0, 1.0, 1.5, 1.5}))];
}

void assignWallFinishes(HouseStyle& s, const FloorPlan& plan, Rng& rng) {
  s.room_finishes.clear();
  if (s.wall_tiles.texture < 0) return;
  s.room_finishes.assign(plan.rooms.size(), WallFinish::kPaint);
  const bool papered = rng.chance(0.4);
  std::vector<int> paperable;
  for (const Room& r : plan.rooms) {
    const std::size_t i = std::size_t(r.index);
    switch (r.type) {
      case RoomType::kBathroom:
      case RoomType::kToilet:
        if (rng.chance(0.85)) s.room_finishes[i] = WallFinish::kTiles;
        break;
      case RoomType::kLivingRoom:
      case RoomType::kBedroom:
      case RoomType::kDiningRoom:
      case RoomType::kOffice:
      case RoomType::kHallway:
        paperable.push_back(r.index);
        if (papered && rng.chance(1.0 / 3)) s.room_finishes[i] = WallFinish::kWallpaper;
        break;
      default: break;
    }
  }
  if (papered && !paperable.empty() && std::none_of(s.room_finishes.begin(), s.room_finishes.end(), [](WallFinish f) {
        return f == WallFinish::kWallpaper;
      }))
    s.room_finishes[std::size_t(paperable[std::size_t(rng.uniformInt(0, int(paperable.size()) - 1))])] =
        WallFinish::kWallpaper;
  // What the walls show at eye height names them: the paper, or the tiles from 1.5 m up.
  for (std::size_t i = 0; i < s.room_finishes.size() && i < s.room_walls.size(); ++i) {
    if (s.room_finishes[i] == WallFinish::kWallpaper) s.room_walls[i] = s.wallpaper;
    if (s.room_finishes[i] == WallFinish::kTiles && s.tile_height >= 1.5f) s.room_walls[i].name = s.wall_tiles.name;
  }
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
  s.textures.push_back(tileTexture({"procedural:tile", 2, 3, Vec3(0.78f, 0.78f, 0.76f), 0.05f, true},
                                   jittered(tile.rgb, rng, 0.03f), tile_b, checker, rng));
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
