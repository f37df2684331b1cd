#include "scenes/furniture.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::scenes {

using assets::Vec3;

const std::vector<std::string>& furnitureCategories() {
  static const std::vector<std::string> v = {
      "bed",       "nightstand", "wardrobe",     "dresser",    "desk",        "chair",           "sofa",
      "armchair",  "coffee table", "tv",         "tv stand",   "bookshelf",   "dining table",    "fridge",
      "stove",     "sink",       "counter",      "toilet",     "bathtub",     "shower",          "washing machine",
      "dryer",     "plant",      "lamp",         "rug",        "painting",    "mirror",          "cabinet",
      "side table", "shelf",     "laundry basket", "shoe rack", "coat rack",  "bench"};
  return v;
}

// ---------------------------------------------------------------------------------------
// Geometry: parts in the item's local frame, turned by quarter turns into the world.
namespace {

Vec2 frontDir(int q) {
  static const Vec2 f[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  return f[q & 3];
}
Vec2 rightDir(int q) { return frontDir((q + 3) & 3); }

Rect footprintAt(const Vec2& c, int q, float w, float d) {
  const float hx = (q & 1) ? 0.5f * d : 0.5f * w, hy = (q & 1) ? 0.5f * w : 0.5f * d;
  return {c.x() - hx, c.y() - hy, c.x() + hx, c.y() + hy};
}

Paint fixedPaint(const char* name, float r, float g, float b) { return Paint{name, Vec3(r, g, b), -1, 1.0f}; }

class Parts {
 public:
  Parts(const Item& it, assets::SceneBuilder& b, int object, MaterialCache& mc)
      : it_(it), b_(b), obj_(object), mc_(mc), c_(it.footprint.center()) {}

  Vec3 world(float x, float y, float z) const {
    float wx = x, wy = y;
    switch (it_.quarter & 3) {
      case 1: wx = -y, wy = x; break;
      case 2: wx = -x, wy = -y; break;
      case 3: wx = y, wy = -x; break;
      default: break;
    }
    return {c_.x() + wx, c_.y() + wy, it_.z0 + z};
  }

  void box(float x0, float y0, float z0, float x1, float y1, float z1, const Paint& p) {
    if (x1 <= x0 || y1 <= y0 || z1 <= z0) return;
    const Vec3 a = world(x0, y0, z0), c = world(x1, y1, z1);
    b_.box(a.cwiseMin(c), a.cwiseMax(c), mc_.get(p), obj_);
    // Visible surface: top, front and sides (the back faces a wall, the bottom the floor).
    const float dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
    area_[p.name] += dx * dy + dx * dz + 2.0f * dy * dz;
  }
  // Vertical cylinder (cone when r_top differs) standing at local (x, y, z).
  void cyl(float x, float y, float z, float r, float h, const Paint& p, int seg = 16, float r_top = -1.0f) {
    if (r_top < 0) r_top = r;
    b_.cylinder(world(x, y, z), r, h, mc_.get(p), obj_, seg, r_top);
    area_[p.name] += float(M_PI) * (r + r_top) * h + float(M_PI) * r_top * r_top;
  }
  // Cylinder lying along local y (its axis points out of the front), from y0 to y1.
  void cylFront(float x, float z, float y0, float y1, float r, const Paint& p, int seg = 20) {
    const int m = mc_.get(p);
    const Vec3 p0 = world(x, y0, z), p1 = world(x, y1, z);
    const Vec3 axis = (p1 - p0).normalized();
    const Vec3 u = Vec3(0, 0, 1), v = axis.cross(u);
    for (int i = 0; i < seg; ++i) {
      const float a0 = 2.0f * float(M_PI) * i / seg, a1 = 2.0f * float(M_PI) * (i + 1) / seg;
      const Vec3 d0 = (u * std::cos(a0) + v * std::sin(a0)) * r, d1 = (u * std::cos(a1) + v * std::sin(a1)) * r;
      tri(p0 + d0, p0 + d1, p1 + d1, d0 + d1, m);
      tri(p0 + d0, p1 + d1, p1 + d0, d0 + d1, m);
      tri(p1, p1 + d0, p1 + d1, axis, m);
      tri(p0, p0 + d1, p0 + d0, -axis, m);
    }
    area_[p.name] += 2.0f * float(M_PI) * r * (y1 - y0) * 0.5f + float(M_PI) * r * r;
  }

  std::string dominant() const {
    std::string best;
    float ba = -1;
    for (const auto& [name, a] : area_)
      if (a > ba) ba = a, best = name;
    return best;
  }

 private:
  // A triangle wound so that its normal points along `out`.
  void tri(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& out, int m) {
    if ((b - a).cross(c - a).dot(out) >= 0) b_.triangle(a, b, c, m, obj_);
    else b_.triangle(a, c, b, m, obj_);
  }
  const Item& it_;
  assets::SceneBuilder& b_;
  int obj_;
  MaterialCache& mc_;
  Vec2 c_;
  std::map<std::string, float> area_;
};

const Paint kWhite = fixedPaint("white", 0.93f, 0.93f, 0.92f);
const Paint kBlackP = fixedPaint("black", 0.08f, 0.08f, 0.09f);
const Paint kMetal = fixedPaint("grey", 0.62f, 0.63f, 0.65f);
const Paint kDark = fixedPaint("black", 0.18f, 0.18f, 0.19f);
const Paint kScreen = fixedPaint("black", 0.05f, 0.07f, 0.11f);
const Paint kGlass = fixedPaint("silver", 0.76f, 0.83f, 0.88f);
const Paint kSoil = fixedPaint("brown", 0.25f, 0.17f, 0.10f);
const Paint kWater = fixedPaint("white", 0.80f, 0.86f, 0.90f);

void legs4(Parts& p, float hw, float hd, float inset, float s, float h, const Paint& c) {
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const float x = sx * (hw - inset), y = sy * (hd - inset);
      p.box(x - s / 2, y - s / 2, 0, x + s / 2, y + s / 2, h, c);
    }
}

// Doors or drawer fronts on the front face: `cols` x `rows` panels over [x0,x1] x [z0,z1].
void fronts(Parts& p, float x0, float x1, float z0, float z1, float y, int cols, int rows, const Paint& c,
            const Paint& handle, bool knobs) {
  const float gap = 0.012f;
  const float cw = (x1 - x0) / cols, rh = (z1 - z0) / rows;
  for (int i = 0; i < cols; ++i)
    for (int j = 0; j < rows; ++j) {
      const float a = x0 + i * cw + gap * 0.5f, b = x0 + (i + 1) * cw - gap * 0.5f;
      const float lo = z0 + j * rh + gap * 0.5f, hi = z0 + (j + 1) * rh - gap * 0.5f;
      p.box(a, y - 0.018f, lo, b, y, hi, c);
      if (knobs) {
        const float hx = 0.5f * (a + b), hz = hi - std::min(0.06f, 0.3f * (hi - lo));
        p.box(hx - 0.05f, y, hz - 0.01f, hx + 0.05f, y + 0.015f, hz + 0.01f, handle);
      } else {
        // A vertical bar on the inner edge (doors opening from the middle).
        const float hx = (cols == 1 || i < cols / 2) ? b - 0.04f : a + 0.04f;
        const float hz = std::min(hi - 0.1f, lo + 0.55f * (hi - lo));
        p.box(hx - 0.01f, y, hz - 0.1f, hx + 0.01f, y + 0.02f, hz + 0.1f, handle);
      }
    }
}

void tableLamp(Parts& p, float x, float y, float z, const Paint& shade) {
  p.cyl(x, y, z, 0.07f, 0.02f, kDark, 12);
  p.cyl(x, y, z + 0.02f, 0.012f, 0.22f, kDark, 8);
  p.cyl(x, y, z + 0.2f, 0.13f, 0.18f, shade, 16, 0.08f);
}

void buildGeometry(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float w = it.w, d = it.d, h = it.h, hw = 0.5f * w, hd = 0.5f * d;
  const std::string& c = it.category;
  const Paint& M = it.main;
  const Paint& S = it.second;
  const Paint& A = it.accent;
  if (c == "bed") {
    const float leg = 0.12f, frame = 0.36f, matt = 0.56f, head = 0.07f;
    legs4(p, hw, hd, 0.05f, 0.07f, leg, M);
    p.box(-hw, -hd + head, leg, hw, hd, frame, M);
    const float blanket_y = -hd + head + 0.34f * (d - head);
    p.box(-hw + 0.03f, -hd + head, frame, hw - 0.03f, blanket_y, matt, kWhite);
    p.box(-hw + 0.01f, blanket_y, frame - 0.04f, hw - 0.01f, hd - 0.01f, matt + 0.03f, S);
    const int n = w > 1.25f ? 2 : 1;
    const float pw = std::min(0.62f, (w - 0.16f) / n - 0.06f);
    for (int i = 0; i < n; ++i) {
      const float cx = -hw + (i + 0.5f) * w / n;
      p.box(cx - pw / 2, -hd + head + 0.04f, matt, cx + pw / 2, -hd + head + 0.38f, matt + 0.13f, kWhite);
    }
    if (it.variant == 2) {
      for (int sx : {-1, 1}) p.cyl(sx * (hw - 0.04f), -hd + 0.04f, 0, 0.04f, h + 0.08f, M, 12);
      p.box(-hw + 0.06f, -hd, 0.3f, hw - 0.06f, -hd + head, h, A);
    } else {
      p.box(-hw, -hd, 0, hw, -hd + head, h, M);
      if (it.variant == 1) p.box(-hw, hd - 0.05f, 0, hw, hd, 0.58f, M);
    }
  } else if (c == "nightstand") {
    if (it.variant == 1) {
      legs4(p, hw, hd, 0.03f, 0.04f, 0.2f, M);
      p.box(-hw, -hd, 0.2f, hw, hd - 0.02f, h, M);
      fronts(p, -hw + 0.02f, hw - 0.02f, 0.22f + 0.5f * (h - 0.2f), h - 0.02f, hd, 1, 1, M, A, true);
    } else {
      p.box(-hw, -hd, 0, hw, hd - 0.02f, h, M);
      fronts(p, -hw + 0.02f, hw - 0.02f, 0.05f, h - 0.03f, hd, 1, 2, M, A, true);
    }
    if (r.chance(0.6)) tableLamp(p, 0, -0.05f * d, h, kWhite);
  } else if (c == "wardrobe") {
    const int doors = w > 1.4f ? 3 : 2;
    p.box(-hw, -hd, 0, hw, hd - 0.02f, 0.08f, it.variant == 1 ? kDark : M);
    p.box(-hw, -hd, 0.08f, hw, hd - 0.02f, h - (it.variant == 2 ? 0.06f : 0.0f), M);
    if (it.variant == 2) p.box(-hw - 0.0f, -hd, h - 0.06f, hw, hd, h, M);  // crown
    fronts(p, -hw + 0.02f, hw - 0.02f, 0.1f, h - 0.1f, hd, doors, 1, M, A, false);
    if (it.variant == 1) p.box(-hw + 0.05f, hd, 0.35f, -hw + w / doors - 0.05f, hd + 0.005f, h - 0.3f, kGlass);
  } else if (c == "dresser") {
    const int rows = it.variant == 1 ? 4 : 3;
    const float base = it.variant == 2 ? 0.15f : 0.05f;
    if (it.variant == 2) legs4(p, hw, hd, 0.04f, 0.05f, base, M);
    else p.box(-hw + 0.02f, -hd, 0, hw - 0.02f, hd - 0.04f, base, kDark);
    p.box(-hw, -hd, base, hw, hd - 0.02f, h, M);
    fronts(p, -hw + 0.02f, hw - 0.02f, base + 0.02f, h - 0.03f, hd, it.variant == 0 ? 2 : 1, rows, M, A, true);
  } else if (c == "desk") {
    const float top = h - 0.03f;
    p.box(-hw, -hd, top, hw, hd, h, M);
    if (it.variant == 0) {
      legs4(p, hw, hd, 0.04f, 0.05f, top, S);
    } else if (it.variant == 1) {
      p.box(-hw, -hd, 0, -hw + 0.03f, hd, top, M);
      p.box(hw - 0.03f, -hd, 0, hw, hd, top, M);
      p.box(-hw + 0.03f, -hd, 0.3f, hw - 0.03f, -hd + 0.02f, top, M);
    } else {
      legs4(p, hw, hd, 0.04f, 0.05f, top, S);
      p.box(hw - 0.45f, -hd + 0.02f, 0, hw - 0.02f, hd - 0.02f, top, M);
      fronts(p, hw - 0.44f, hw - 0.03f, 0.03f, top - 0.02f, hd - 0.005f, 1, 3, M, A, true);
    }
    if (r.chance(0.7)) {  // a monitor on a stand
      const float mw = std::min(0.6f, 0.5f * w);
      p.box(-0.1f, -hd + 0.08f, h, 0.1f, -hd + 0.25f, h + 0.02f, kDark);
      p.box(-0.02f, -hd + 0.12f, h + 0.02f, 0.02f, -hd + 0.15f, h + 0.14f, kDark);
      p.box(-mw / 2, -hd + 0.15f, h + 0.1f, mw / 2, -hd + 0.18f, h + 0.45f, kBlackP);
      p.box(-mw / 2 + 0.015f, -hd + 0.18f, h + 0.115f, mw / 2 - 0.015f, -hd + 0.185f, h + 0.435f, kScreen);
    }
  } else if (c == "chair") {
    const float seat = 0.45f;
    if (it.variant == 2) {  // office chair: star base on a post
      p.box(-0.3f, -0.03f, 0.03f, 0.3f, 0.03f, 0.07f, kDark);
      p.box(-0.03f, -0.3f, 0.03f, 0.03f, 0.3f, 0.07f, kDark);
      for (float x : {-0.26f, 0.26f}) p.cyl(x, 0, 0, 0.03f, 0.03f, kDark, 8);
      for (float y : {-0.26f, 0.26f}) p.cyl(0, y, 0, 0.03f, 0.03f, kDark, 8);
      p.cyl(0, 0, 0.07f, 0.03f, seat - 0.12f, kMetal, 10);
      p.box(-hw + 0.02f, -hd + 0.04f, seat - 0.07f, hw - 0.02f, hd - 0.02f, seat, M);
      p.box(-hw + 0.04f, -hd, seat + 0.05f, hw - 0.04f, -hd + 0.06f, h, M);
      p.box(-0.03f, -hd + 0.02f, seat - 0.05f, 0.03f, -hd + 0.05f, seat + 0.1f, kDark);
      for (int sx : {-1, 1}) p.box(sx > 0 ? hw - 0.03f : -hw, -hd + 0.1f, seat + 0.16f, sx > 0 ? hw : -hw + 0.03f, hd - 0.1f, seat + 0.19f, kDark);
    } else {
      legs4(p, hw, hd, 0.03f, 0.035f, seat - 0.04f, S);
      p.box(-hw, -hd, seat - 0.04f, hw, hd, seat, M);
      if (it.variant == 0) {
        p.box(-hw + 0.01f, -hd, seat, hw - 0.01f, -hd + 0.035f, h, M);
      } else {
        for (int sx : {-1, 1}) p.box(sx * hw - (sx > 0 ? 0.035f : 0.0f), -hd, seat, sx * hw + (sx < 0 ? 0.035f : 0.0f), -hd + 0.035f, h, S);
        p.box(-hw, -hd, h - 0.08f, hw, -hd + 0.035f, h, S);
        for (float x : {-0.1f, 0.0f, 0.1f}) p.box(x - 0.015f, -hd + 0.005f, seat, x + 0.015f, -hd + 0.03f, h - 0.08f, S);
      }
    }
  } else if (c == "sofa" || c == "armchair") {
    const float arm = it.variant == 1 ? 0.09f : 0.17f;
    const float arm_h = it.variant == 2 ? 0.56f : 0.64f;
    const float seat = 0.44f, base = 0.1f;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) p.cyl(sx * (hw - 0.06f), sy * (hd - 0.06f), 0, 0.025f, base, S, 8);
    p.box(-hw, -hd, base, hw, hd, seat - 0.1f, M);
    p.box(-hw, -hd, base, hw, -hd + 0.2f, h, M);
    for (int sx : {-1, 1}) p.box(sx > 0 ? hw - arm : -hw, -hd + 0.2f, base, sx > 0 ? hw : -hw + arm, hd, arm_h, M);
    const int n = c == "armchair" ? 1 : (w > 1.95f ? 3 : 2);
    const float x0 = -hw + arm, cw = (w - 2 * arm) / n;
    for (int i = 0; i < n; ++i) {
      p.box(x0 + i * cw + 0.005f, -hd + 0.2f, seat - 0.1f, x0 + (i + 1) * cw - 0.005f, hd - 0.02f, seat + 0.04f, M);
      if (it.variant != 1)
        p.box(x0 + i * cw + 0.01f, -hd + 0.2f, seat + 0.04f, x0 + (i + 1) * cw - 0.01f, -hd + 0.34f, h - 0.04f, M);
    }
    if (c == "sofa" && r.chance(0.7)) {  // cushions in an accent colour
      for (int sx : {-1, 1}) p.box(sx * (hw - arm - 0.22f) - 0.18f, -hd + 0.34f, seat + 0.04f, sx * (hw - arm - 0.22f) + 0.18f, -hd + 0.46f, std::min(h, seat + 0.36f), A);
    }
  } else if (c == "coffee table" || c == "dining table" || c == "side table") {
    const float th = c == "dining table" ? 0.04f : 0.035f;
    if (it.variant == 1) {  // round on a pedestal
      const float rad = std::min(hw, hd);
      p.cyl(0, 0, h - th, rad, th, M, 28);
      p.cyl(0, 0, 0.0f, 0.06f, h - th, S, 12);
      p.cyl(0, 0, 0.0f, std::min(0.3f, 0.6f * rad), 0.03f, S, 16);
    } else {
      p.box(-hw, -hd, h - th, hw, hd, h, M);
      const float leg = c == "dining table" ? 0.065f : 0.045f;
      legs4(p, hw, hd, 0.05f, leg, h - th, it.variant == 2 ? S : M);
      if (c == "coffee table" && it.variant == 2) p.box(-hw + 0.06f, -hd + 0.06f, 0.1f, hw - 0.06f, hd - 0.06f, 0.13f, M);
      if (c == "dining table" && it.variant == 2) p.box(-hw + 0.07f, -0.03f, 0.12f, hw - 0.07f, 0.03f, 0.18f, S);
      if (c == "side table" && r.chance(0.4)) tableLamp(p, 0, 0, h, A);
    }
  } else if (c == "tv stand") {
    const float base = it.variant == 1 ? 0.12f : 0.03f;
    if (it.variant == 1) legs4(p, hw, hd, 0.05f, 0.04f, base, kDark);
    p.box(-hw, -hd, base, hw, hd - 0.01f, h, M);
    const int cells = w > 1.5f ? 3 : 2;
    const float cw = (w - 0.06f) / cells;
    for (int i = 0; i < cells; ++i) {
      const float a = -hw + 0.03f + i * cw + 0.015f, b = -hw + 0.03f + (i + 1) * cw - 0.015f;
      p.box(a, hd - 0.01f, base + 0.04f, b, hd, h - 0.04f, i == 1 ? kDark : M);
    }
  } else if (c == "tv") {
    p.box(-0.18f, -hd, 0, 0.18f, hd, 0.02f, kDark);
    p.box(-0.03f, -0.02f, 0.02f, 0.03f, 0.02f, 0.1f, kDark);
    p.box(-hw, -0.03f, 0.08f, hw, 0.02f, h, kBlackP);
    p.box(-hw + 0.02f, 0.02f, 0.1f, hw - 0.02f, 0.025f, h - 0.02f, kScreen);
  } else if (c == "bookshelf" || c == "shelf") {
    const bool open = c == "shelf";
    const float s = 0.02f;
    const int shelves = std::max(3, int((h - 0.1f) / 0.36f));
    if (open) {
      for (int sx : {-1, 1})
        for (int sy : {-1, 1}) p.box(sx * hw - (sx > 0 ? 0.03f : 0), sy * hd - (sy > 0 ? 0.03f : 0), 0, sx * hw + (sx < 0 ? 0.03f : 0), sy * hd + (sy < 0 ? 0.03f : 0), h, S);
    } else {
      p.box(-hw, -hd, 0, -hw + s, hd, h, M);
      p.box(hw - s, -hd, 0, hw, hd, h, M);
      p.box(-hw + s, -hd, 0, hw - s, -hd + 0.01f, h, M);
      p.box(-hw + s, -hd, h - s, hw - s, hd, h, M);
    }
    const float step = (h - 0.06f) / shelves;
    for (int i = 0; i < shelves; ++i) {
      const float z = 0.04f + i * step;
      p.box(-hw + (open ? 0.0f : s), -hd + (open ? 0.0f : 0.01f), z, hw - (open ? 0.0f : s), hd, z + s, M);
      // Contents: books standing in a row, or folded clothes and boxes on open shelves.
      float x = -hw + s + 0.01f;
      while (x < hw - s - 0.06f) {
        if (r.chance(0.15)) {
          x += r.uniform(0.05f, 0.2f);
          continue;
        }
        const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.06f);
        if (open) {
          const float bw = r.uniform(0.22f, 0.35f), bh = std::min(step - 0.08f, r.uniform(0.1f, 0.25f));
          if (x + bw > hw - 0.03f) break;
          p.box(x, -hd + 0.04f, z + s, x + bw, hd - 0.04f, z + s + bh, col);
          x += bw + r.uniform(0.02f, 0.06f);
        } else {
          const float bw = r.uniform(0.025f, 0.05f), bh = std::min(step - 0.06f, r.uniform(0.17f, 0.28f));
          if (x + bw > hw - s - 0.01f) break;
          p.box(x, -hd + 0.02f, z + s, x + bw, hd - r.uniform(0.02f, 0.05f), z + s + bh, col);
          x += bw + 0.003f;
        }
      }
    }
  } else if (c == "cabinet") {
    if (it.variant == 1) {  // wall cabinet (kitchen, bathroom)
      p.box(-hw, -hd, 0, hw, hd - 0.02f, h, M);
      fronts(p, -hw + 0.01f, hw - 0.01f, 0.01f, h - 0.01f, hd, w > 0.7f ? 2 : 1, 1, M, A, false);
    } else {
      const float base = it.variant == 2 ? 0.03f : 0.14f;
      if (it.variant == 2) p.box(-hw, -hd, 0, hw, hd - 0.02f, base, kDark);
      else legs4(p, hw, hd, 0.05f, 0.04f, base, S);
      p.box(-hw, -hd, base, hw, hd - 0.02f, h, M);
      fronts(p, -hw + 0.02f, hw - 0.02f, base + 0.02f, h - 0.03f, hd, std::max(2, int(w / 0.45f)), 1, M, A, false);
    }
  } else if (c == "fridge") {
    p.box(-hw, -hd, 0, hw, hd - 0.03f, h, M);
    const float split = it.variant == 1 ? h : h * 0.62f;
    if (it.variant == 1) {  // side by side
      fronts(p, -hw + 0.005f, hw - 0.005f, 0.02f, h - 0.01f, hd, 2, 1, M, kMetal, false);
    } else {
      p.box(-hw + 0.005f, hd - 0.03f, 0.02f, hw - 0.005f, hd, split - 0.01f, M);
      p.box(-hw + 0.005f, hd - 0.03f, split + 0.01f, hw - 0.005f, hd, h - 0.01f, M);
      p.box(hw - 0.07f, hd, split - 0.45f, hw - 0.05f, hd + 0.0f + 0.0f, split - 0.1f, kMetal);
      p.box(hw - 0.07f, hd - 0.03f, split - 0.45f, hw - 0.045f, hd, split - 0.1f, kMetal);
      p.box(hw - 0.07f, hd - 0.03f, split + 0.08f, hw - 0.045f, hd, split + 0.3f, kMetal);
      p.box(-hw, hd - 0.032f, split - 0.012f, hw, hd - 0.028f, split + 0.012f, kDark);
    }
  } else if (c == "stove") {
    p.box(-hw, -hd, 0, hw, hd - 0.02f, h - 0.03f, M);
    p.box(-hw, -hd, h - 0.03f, hw, hd, h, kDark);
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        p.cyl(sx * 0.14f, sy * 0.13f - 0.03f, h, 0.085f, 0.008f, kBlackP, 16);
        if (it.variant == 1) p.cyl(sx * 0.14f, sy * 0.13f - 0.03f, h + 0.008f, 0.04f, 0.012f, kMetal, 10);
      }
    p.box(-hw + 0.05f, hd - 0.02f, 0.12f, hw - 0.05f, hd, h - 0.2f, M);
    p.box(-hw + 0.1f, hd, 0.2f, hw - 0.1f, hd + 0.003f, h - 0.32f, kScreen);
    p.box(-hw + 0.07f, hd, h - 0.26f, hw - 0.07f, hd + 0.02f, h - 0.24f, kMetal);
    for (int i = 0; i < 4; ++i) p.box(-0.2f + i * 0.13f - 0.015f, hd, h - 0.12f, -0.2f + i * 0.13f + 0.015f, hd + 0.02f, h - 0.09f, kDark);
  } else if (c == "counter" || (c == "sink" && it.variant == 2)) {
    const float top = h - 0.04f;
    p.box(-hw, -hd, 0, hw, hd - 0.06f, 0.1f, kDark);
    p.box(-hw, -hd, 0.1f, hw, hd - 0.03f, top, M);
    p.box(-hw, -hd, top, hw, hd, h, S);
    if (it.variant == 1 && c == "counter") fronts(p, -hw + 0.01f, hw - 0.01f, 0.11f, top - 0.01f, hd - 0.01f, 1, 3, M, A, true);
    else fronts(p, -hw + 0.01f, hw - 0.01f, 0.11f, top - 0.01f, hd - 0.01f, w > 0.7f ? 2 : 1, 1, M, A, false);
    if (c == "sink") {
      p.box(-hw + 0.08f, -hd + 0.1f, h, hw - 0.08f, hd - 0.08f, h + 0.005f, kMetal);
      p.box(-hw + 0.11f, -hd + 0.13f, h + 0.005f, hw - 0.11f, hd - 0.11f, h + 0.006f, kDark);
      p.cyl(0, -hd + 0.06f, h, 0.02f, 0.3f, kMetal, 10);
      p.box(-0.015f, -hd + 0.05f, h + 0.28f, 0.015f, -hd + 0.22f, h + 0.31f, kMetal);
    }
  } else if (c == "sink") {
    const float top = h;
    if (it.variant == 0) {  // vanity
      p.box(-hw, -hd, 0, hw, hd - 0.02f, top - 0.05f, M);
      fronts(p, -hw + 0.02f, hw - 0.02f, 0.05f, top - 0.08f, hd, 2, 1, M, kMetal, false);
      p.box(-hw, -hd, top - 0.05f, hw, hd, top, kWhite);
    } else {  // pedestal
      p.cyl(0, -0.03f, 0, 0.08f, top - 0.1f, kWhite, 14, 0.1f);
      p.box(-hw, -hd, top - 0.14f, hw, hd, top, kWhite);
    }
    p.cyl(0, 0.02f, top, std::min(0.2f, hw - 0.05f), 0.06f, kWhite, 20);
    p.cyl(0, 0.02f, top + 0.06f, std::min(0.17f, hw - 0.08f), 0.002f, kWater, 20);
    p.cyl(0, -hd + 0.05f, top, 0.018f, 0.2f, kMetal, 10);
    p.box(-0.012f, -hd + 0.04f, top + 0.18f, 0.012f, -hd + 0.16f, top + 0.2f, kMetal);
  } else if (c == "toilet") {
    p.box(-0.19f, -hd, 0.38f, 0.19f, -hd + 0.19f, 0.78f, M);
    p.box(-0.05f, -hd + 0.05f, 0.78f, 0.05f, -hd + 0.12f, 0.79f, kMetal);
    const float by = -hd + 0.19f + 0.19f;
    p.box(-0.12f, -hd + 0.12f, 0.0f, 0.12f, by, 0.38f, M);
    p.cyl(0, by, 0, 0.13f, 0.38f, M, 18, 0.19f);
    p.cyl(0, by, 0.38f, 0.2f, 0.03f, S, 18);
    if (it.variant == 1) p.box(-0.19f, -hd + 0.19f, 0.41f, 0.19f, -hd + 0.22f, 0.8f, S);  // lid up
  } else if (c == "bathtub") {
    const float lift = it.variant == 1 ? 0.12f : 0.0f;
    if (it.variant == 1)
      for (int sx : {-1, 1})
        for (int sy : {-1, 1}) p.cyl(sx * (hw - 0.12f), sy * (hd - 0.1f), 0, 0.04f, lift, kMetal, 8);
    p.box(-hw, -hd, lift, hw, hd, h, M);
    p.box(-hw + 0.08f, -hd + 0.08f, h, hw - 0.08f, hd - 0.08f, h + 0.004f, kWater);
    p.cyl(-hw + 0.05f, 0, h, 0.02f, 0.2f, kMetal, 10);
    p.box(-hw + 0.04f, -0.015f, h + 0.18f, -hw + 0.2f, 0.015f, h + 0.21f, kMetal);
  } else if (c == "shower") {
    p.box(-hw, -hd, 0, hw, hd, 0.08f, M);
    p.box(-hw + 0.05f, -hd + 0.05f, 0.08f, hw - 0.05f, hd - 0.05f, 0.085f, kWater);
    // Glass on the open sides: a fixed front half and one side.
    p.box(-hw, hd - 0.015f, 0.08f, 0.0f, hd, h, kGlass);
    p.box(hw - 0.015f, -hd, 0.08f, hw, hd, h, kGlass);
    p.box(-hw, hd - 0.03f, h - 0.03f, hw, hd, h, kMetal);
    p.cyl(-hw + 0.1f, -hd + 0.05f, 0.8f, 0.015f, 1.2f, kMetal, 8);
    p.cyl(-hw + 0.1f, -hd + 0.2f, 1.95f, 0.09f, 0.03f, kMetal, 16);
  } else if (c == "washing machine" || c == "dryer") {
    p.box(-hw, -hd, 0, hw, hd - 0.01f, h, M);
    p.box(-hw + 0.02f, hd - 0.01f, h - 0.13f, hw - 0.02f, hd, h - 0.02f, it.variant == 1 ? kDark : kMetal);
    p.cylFront(hw - 0.12f, h - 0.075f, hd, hd + 0.02f, 0.03f, kWhite, 12);
    const float dz = 0.42f;
    p.cylFront(0, dz, hd - 0.01f, hd + 0.03f, 0.2f, c == "dryer" ? kWhite : kMetal, 24);
    p.cylFront(0, dz, hd + 0.03f, hd + 0.035f, 0.15f, c == "dryer" ? kMetal : kScreen, 24);
  } else if (c == "plant") {
    const float pr = std::min(hw, hd) * 0.6f, ph = std::min(0.4f, 0.35f * h);
    p.cyl(0, 0, 0, pr * 0.75f, ph, S, 16, pr);
    p.cyl(0, 0, ph - 0.02f, pr * 0.95f, 0.021f, kSoil, 16);
    const float fr = std::min(hw, hd);
    if (it.variant == 0) {  // bush: stacked discs
      const float fh = h - ph;
      p.cyl(0, 0, ph, fr * 0.6f, fh * 0.3f, M, 14, fr);
      p.cyl(0, 0, ph + fh * 0.3f, fr, fh * 0.4f, M, 14, fr * 0.8f);
      p.cyl(0, 0, ph + fh * 0.7f, fr * 0.8f, fh * 0.3f, M, 14, fr * 0.25f);
    } else if (it.variant == 1) {  // small tree: trunk and two cones
      p.cyl(0, 0, ph, 0.025f, 0.35f * (h - ph), kSoil, 8);
      p.cyl(0, 0, ph + 0.3f * (h - ph), fr, 0.45f * (h - ph), M, 14, fr * 0.35f);
      p.cyl(0, 0, ph + 0.6f * (h - ph), fr * 0.7f, 0.4f * (h - ph), M, 14, 0.0f);
    } else {  // tall leaves
      for (int i = 0; i < 6; ++i) {
        const float a = float(i) * 1.047f, lh = (h - ph) * r.uniform(0.6f, 1.0f);
        const float x = std::cos(a) * pr * 0.5f, y = std::sin(a) * pr * 0.5f;
        p.box(x - 0.04f, y - 0.04f, ph, x + 0.04f, y + 0.04f, ph + lh, M);
        p.box(x * 2.2f - 0.05f, y * 2.2f - 0.03f, ph + 0.3f * lh, x * 2.2f + 0.05f, y * 2.2f + 0.03f, ph + 0.8f * lh, M);
      }
    }
  } else if (c == "lamp") {
    p.cyl(0, 0, 0, 0.15f, 0.03f, S, 16);
    p.cyl(0, 0, 0.03f, 0.015f, h - 0.35f, S, 8);
    if (it.variant == 1) p.cyl(0, 0, h - 0.36f, std::min(hw, hd), 0.36f, M, 18, std::min(hw, hd));
    else p.cyl(0, 0, h - 0.34f, std::min(hw, hd), 0.34f, M, 18, std::min(hw, hd) * 0.6f);
  } else if (c == "rug") {
    if (it.variant == 1) {
      p.cyl(0, 0, 0, std::min(hw, hd), 0.008f, M, 32);
      p.cyl(0, 0, 0.008f, std::min(hw, hd) * 0.75f, 0.002f, S, 32);
    } else {
      p.box(-hw, -hd, 0, hw, hd, 0.008f, M);
      p.box(-hw + 0.12f, -hd + 0.12f, 0.008f, hw - 0.12f, hd - 0.12f, 0.01f, S);
      if (it.variant == 2)
        for (int i = 0; i < 3; ++i) {
          const float y = -hd + (i + 1) * d / 4;
          p.box(-hw + 0.12f, y - 0.05f, 0.01f, hw - 0.12f, y + 0.05f, 0.011f, M);
        }
    }
  } else if (c == "painting") {
    p.box(-hw, -hd, 0, hw, hd, h, S);
    p.box(-hw + 0.04f, hd, 0.04f, hw - 0.04f, hd + 0.003f, h - 0.04f, M);
    if (it.variant == 1) {  // landscape: sky, ground, sun
      p.box(-hw + 0.04f, hd + 0.003f, 0.04f, hw - 0.04f, hd + 0.005f, 0.4f * h, fixedPaint("green", 0.25f, 0.5f, 0.25f));
      p.cylFront(0.25f * w, 0.7f * h, hd + 0.003f, hd + 0.006f, 0.08f * h, fixedPaint("yellow", 0.95f, 0.8f, 0.2f), 16);
    } else {  // abstract blocks
      for (int i = 0; i < 3; ++i) {
        const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.05f);
        const float bx = r.uniform(-hw + 0.06f, 0.0f), bz = r.uniform(0.06f, 0.5f * h);
        p.box(bx, hd + 0.003f, bz, bx + r.uniform(0.1f, hw), hd + 0.005f + 0.001f * i, bz + r.uniform(0.08f, 0.4f * h), col);
      }
    }
  } else if (c == "mirror") {
    p.box(-hw, -hd, 0, hw, hd, h, M);
    p.box(-hw + 0.03f, hd, 0.03f, hw - 0.03f, hd + 0.003f, h - 0.03f, kGlass);
  } else if (c == "laundry basket") {
    p.cyl(0, 0, 0, std::min(hw, hd) * 0.85f, h, M, 16, std::min(hw, hd));
    p.cyl(0, 0, h - 0.1f, std::min(hw, hd) * 0.9f, 0.101f, S, 16, std::min(hw, hd) * 0.92f);
  } else if (c == "shoe rack") {
    p.box(-hw, -hd, 0, -hw + 0.02f, hd, h, M);
    p.box(hw - 0.02f, -hd, 0, hw, hd, h, M);
    const int levels = h > 0.5f ? 3 : 2;
    for (int i = 0; i < levels; ++i) {
      const float z = 0.03f + i * (h - 0.05f) / (levels - 1);
      p.box(-hw + 0.02f, -hd, z - 0.02f, hw - 0.02f, hd, z, M);
      if (i + 1 == levels) break;
      for (float x = -hw + 0.06f; x < hw - 0.2f; x += r.uniform(0.2f, 0.3f)) {
        const Paint col = namedPaint(r.chance(0.5) ? "black" : r.pick(furnitureColorNames()), r, 0.05f);
        p.box(x, -hd + 0.03f, z, x + 0.08f, hd - 0.02f, z + 0.09f, col);
        p.box(x + 0.09f, -hd + 0.03f, z, x + 0.17f, hd - 0.02f, z + 0.09f, col);
      }
    }
  } else if (c == "coat rack") {
    if (it.variant == 1) {  // wall board with hooks and coats
      p.box(-hw, -hd, h - 0.12f, hw, -hd + 0.025f, h, M);
      for (float x = -hw + 0.15f; x < hw - 0.12f; x += 0.25f) {
        p.box(x - 0.01f, -hd + 0.025f, h - 0.09f, x + 0.01f, -hd + 0.08f, h - 0.07f, kMetal);
        if (r.chance(0.7)) {
          const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.05f);
          p.box(x - 0.12f, -hd + 0.03f, h - 0.8f, x + 0.12f, -hd + 0.16f, h - 0.1f, col);
        }
      }
    } else {  // free-standing pole
      p.cyl(0, 0, 0, 0.2f, 0.03f, M, 16);
      p.cyl(0, 0, 0.03f, 0.02f, h - 0.03f, M, 8);
      for (int i = 0; i < 4; ++i) {
        const Vec2 dir = frontDir(i);
        p.box(dir.x() * 0.12f - 0.015f, dir.y() * 0.12f - 0.015f, h - 0.15f, dir.x() * 0.12f + 0.015f, dir.y() * 0.12f + 0.015f, h - 0.12f, M);
      }
      const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.05f);
      p.box(-0.15f, 0.02f, h - 0.85f, 0.15f, 0.14f, h - 0.14f, col);
    }
  } else if (c == "bench") {
    if (it.variant == 1) {
      p.box(-hw, -hd, 0, hw, hd, h - 0.06f, M);
      p.box(-hw + 0.02f, -hd + 0.02f, h - 0.06f, hw - 0.02f, hd - 0.02f, h, S);
    } else {
      p.box(-hw, -hd, h - 0.05f, hw, hd, h, M);
      for (int sx : {-1, 1}) p.box(sx * (hw - 0.06f) - 0.025f, -hd + 0.03f, 0, sx * (hw - 0.06f) + 0.025f, hd - 0.03f, h - 0.05f, M);
    }
  } else {
    p.box(-hw, -hd, 0, hw, hd, h, M);
  }
}

}  // namespace

std::string buildItem(const Item& item, assets::SceneBuilder& b, int object, MaterialCache& materials) {
  // Handles, knobs and doors stick out of the front by up to 4 cm: build the body that much
  // shallower, back still at the wall, so that the whole piece stays inside its footprint.
  Item g = item;
  static const std::vector<std::string> fronted = {"nightstand", "wardrobe", "dresser", "desk", "cabinet",
                                                   "counter", "sink", "fridge", "stove", "washing machine",
                                                   "dryer", "tv stand", "painting", "mirror"};
  const bool has_front = std::find(fronted.begin(), fronted.end(), item.category) != fronted.end();
  const float m = has_front ? std::min(0.04f, 0.3f * item.d) : 0.0f;
  g.d = item.d - m;
  g.footprint = footprintAt(item.footprint.center() - frontDir(item.quarter) * (0.5f * m), item.quarter, g.w, g.d);
  Parts p(g, b, object, materials);
  buildGeometry(g, p);
  return p.dominant();
}

// ---------------------------------------------------------------------------------------
// Occupancy grids.

bool RoomGrid::cellOf(const Vec2& p, int& i, int& j) const {
  i = int(std::lround((p.x() - x0) / kGridCell));
  j = int(std::lround((p.y() - y0) / kGridCell));
  return i >= 0 && j >= 0 && i < nx && j < ny;
}

RoomGrid roomGrid(const Rect& in, const std::vector<Rect>& obstacles, float radius) {
  RoomGrid g;
  // Cell centres at world multiples of kGridCell, so every grid over the house agrees.
  const int i0 = int(std::ceil((in.x0 + radius) / kGridCell - 1e-4f));
  const int i1 = int(std::floor((in.x1 - radius) / kGridCell + 1e-4f));
  const int j0 = int(std::ceil((in.y0 + radius) / kGridCell - 1e-4f));
  const int j1 = int(std::floor((in.y1 - radius) / kGridCell + 1e-4f));
  g.x0 = i0 * kGridCell, g.y0 = j0 * kGridCell;
  g.nx = std::max(0, i1 - i0 + 1), g.ny = std::max(0, j1 - j0 + 1);
  g.free.assign(std::size_t(g.nx) * std::size_t(g.ny), 1);
  for (const Rect& o : obstacles) {
    const Rect big{o.x0 - radius, o.y0 - radius, o.x1 + radius, o.y1 + radius};
    const int a0 = std::max(0, int(std::floor((big.x0 - g.x0) / kGridCell)));
    const int a1 = std::min(g.nx - 1, int(std::ceil((big.x1 - g.x0) / kGridCell)));
    const int b0 = std::max(0, int(std::floor((big.y0 - g.y0) / kGridCell)));
    const int b1 = std::min(g.ny - 1, int(std::ceil((big.y1 - g.y0) / kGridCell)));
    for (int j = b0; j <= b1; ++j)
      for (int i = a0; i <= a1; ++i)
        if (o.distanceTo(g.center(i, j)) <= radius) g.free[std::size_t(j) * g.nx + i] = 0;
  }
  return g;
}

std::vector<std::uint8_t> floodFrom(const RoomGrid& g, const Vec2& seed) {
  std::vector<std::uint8_t> seen(g.free.size(), 0);
  int si, sj;
  if (!g.cellOf(seed, si, sj) || !g.at(si, sj)) return {};
  std::vector<int> stack{sj * g.nx + si};
  seen[std::size_t(stack[0])] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int i = c % g.nx, j = c / g.nx;
    const int ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
    for (int k = 0; k < 4; ++k) {
      if (!g.at(ni[k], nj[k])) continue;
      const int n = nj[k] * g.nx + ni[k];
      if (!seen[std::size_t(n)]) seen[std::size_t(n)] = 1, stack.push_back(n);
    }
  }
  return seen;
}

Vec2 doorSeed(const FloorPlan& plan, const Door& d, int room) {
  const Rect z = d.clearZone(room, plan.wall_thickness, kDoorClearDepth, 0.0f);
  const float face_off = 0.55f;
  const Vec2 c = d.center();
  if (d.vertical) return {room == d.room_a ? z.x1 - face_off : z.x0 + face_off, c.y()};
  return {c.x(), room == d.room_a ? z.y1 - face_off : z.y0 + face_off};
}

// ---------------------------------------------------------------------------------------
// Placement.
namespace {

struct Ctx {
  const FloorPlan& plan;
  const Room& room;
  const HouseStyle& style;
  Rng& rng;
  Rect in;
  std::vector<Rect> zones;
  std::vector<Vec2> seeds;
  std::vector<Item> items;
  std::size_t base_free = 0;
  bool essential = false;  // the room's defining pieces need only keep the doors connected
};

float rnd(Ctx& c, float a, float b) { return c.rng.uniform(a, b); }

Paint woodOrPainted(Ctx& c, double painted = 0.2) {
  const double u = c.rng.uniform();
  if (u < painted) {
    static const std::vector<std::string> p = {"white", "black", "grey", "white", "blue", "green"};
    return namedPaint(c.rng.pick(p), c.rng, 0.03f);
  }
  return u < painted + 0.15 ? c.style.wood_dark : c.style.wood;
}

Paint fabric(Ctx& c) {
  const int k = c.rng.weighted({3.0, 2.0, 1.0});
  return c.style.fabrics[std::size_t(k)];
}

// A new item of category `cat` with sizes and paints drawn for it (placement comes later).
Item make(Ctx& c, const std::string& cat, int variant = -1) {
  Item it;
  it.category = cat;
  it.room = c.room.index;
  it.seed = c.rng.next();
  it.accent = namedPaint("grey", c.rng, 0.02f);
  auto v = [&](int n) { return variant >= 0 ? variant : c.rng.uniformInt(0, n - 1); };
  auto set = [&](float w0, float w1, float d0, float d1, float h0, float h1) {
    it.w = rnd(c, w0, w1), it.d = rnd(c, d0, d1), it.h = rnd(c, h0, h1);
  };
  const float wall_h = c.plan.wall_height;
  if (cat == "bed") {
    const bool dbl = c.room.interior.width() > 2.9f && c.room.interior.height() > 2.9f && c.rng.chance(0.8);
    set(dbl ? 1.4f : 0.9f, dbl ? 1.8f : 1.05f, 2.0f, 2.15f, 0.9f, 1.2f);
    it.variant = v(3), it.main = woodOrPainted(c, 0.25), it.second = fabric(c), it.accent = fabric(c);
  } else if (cat == "nightstand") {
    set(0.4f, 0.5f, 0.38f, 0.45f, 0.5f, 0.6f);
    it.variant = v(2), it.main = woodOrPainted(c);
  } else if (cat == "wardrobe") {
    set(1.0f, 1.8f, 0.55f, 0.62f, 1.9f, std::min(2.2f, wall_h - 0.15f));
    it.variant = v(3), it.main = woodOrPainted(c, 0.3);
  } else if (cat == "dresser") {
    set(0.8f, 1.2f, 0.45f, 0.5f, 0.8f, 1.0f);
    it.variant = v(3), it.main = woodOrPainted(c, 0.3);
  } else if (cat == "desk") {
    set(1.0f, 1.5f, 0.6f, 0.72f, 0.73f, 0.76f);
    it.variant = v(3), it.main = woodOrPainted(c, 0.3), it.second = namedPaint(c.rng.chance(0.5) ? "black" : "grey", c.rng);
  } else if (cat == "chair") {
    it.variant = v(2);
    set(0.44f, 0.48f, 0.48f, 0.52f, 0.85f, 0.95f);
    it.main = c.rng.chance(0.6) ? woodOrPainted(c, 0.3) : fabric(c);
    it.second = c.rng.chance(0.5) ? it.main : woodOrPainted(c, 0.3);
  } else if (cat == "office chair") {
    it.category = "chair";
    it.variant = 2;
    set(0.6f, 0.62f, 0.6f, 0.62f, 0.95f, 1.05f);
    it.main = c.rng.chance(0.5) ? namedPaint("black", c.rng) : fabric(c);
  } else if (cat == "sofa") {
    set(1.6f, 2.3f, 0.85f, 0.95f, 0.8f, 0.9f);
    it.variant = v(3), it.main = fabric(c), it.second = namedPaint("black", c.rng), it.accent = fabric(c);
  } else if (cat == "armchair") {
    set(0.8f, 0.95f, 0.8f, 0.9f, 0.8f, 0.95f);
    it.variant = v(3), it.main = c.rng.chance(0.5) ? c.style.fabrics[0] : fabric(c), it.second = namedPaint("black", c.rng);
  } else if (cat == "coffee table") {
    it.variant = v(3);
    set(0.9f, 1.3f, 0.5f, 0.7f, 0.4f, 0.46f);
    if (it.variant == 1) it.d = it.w = rnd(c, 0.7f, 0.9f);
    it.main = woodOrPainted(c, 0.3), it.second = namedPaint("black", c.rng);
  } else if (cat == "dining table") {
    it.variant = v(3);
    set(1.2f, 1.8f, 0.8f, 1.0f, 0.74f, 0.77f);
    if (it.variant == 1) it.d = it.w = rnd(c, 1.0f, 1.2f);
    it.main = woodOrPainted(c, 0.25), it.second = woodOrPainted(c, 0.5);
  } else if (cat == "side table") {
    it.variant = v(2);
    it.w = it.d = rnd(c, 0.4f, 0.55f), it.h = rnd(c, 0.5f, 0.62f);
    it.main = woodOrPainted(c, 0.3), it.second = namedPaint("black", c.rng), it.accent = namedPaint("white", c.rng);
  } else if (cat == "tv stand") {
    set(1.2f, 1.8f, 0.4f, 0.45f, 0.45f, 0.55f);
    it.variant = v(2), it.main = woodOrPainted(c, 0.35);
  } else if (cat == "tv") {
    set(0.9f, 1.4f, 0.22f, 0.24f, 0.6f, 0.85f);
    it.variant = 0, it.main = namedPaint("black", c.rng);
  } else if (cat == "bookshelf") {
    set(0.8f, 1.2f, 0.3f, 0.35f, 1.6f, std::min(2.0f, wall_h - 0.2f));
    it.variant = 0, it.main = woodOrPainted(c, 0.3);
  } else if (cat == "shelf") {
    set(0.8f, 1.2f, 0.35f, 0.45f, 1.6f, std::min(2.0f, wall_h - 0.2f));
    it.variant = 0, it.main = woodOrPainted(c, 0.5), it.second = namedPaint(c.rng.chance(0.5) ? "grey" : "black", c.rng);
  } else if (cat == "cabinet") {
    it.variant = v(3);
    if (it.variant == 1) set(0.6f, 1.0f, 0.33f, 0.36f, 0.65f, 0.75f);
    else set(1.0f, 1.6f, 0.42f, 0.48f, 0.75f, 0.9f);
    it.main = woodOrPainted(c, 0.35), it.second = namedPaint("black", c.rng);
  } else if (cat == "wall cabinet") {
    it.category = "cabinet";
    it.variant = 1;
    set(0.6f, 0.6f, 0.33f, 0.36f, 0.65f, 0.72f);
    it.main = c.style.cabinet;
  } else if (cat == "fridge") {
    set(0.62f, 0.75f, 0.66f, 0.72f, 1.75f, 1.95f);
    it.variant = it.w > 0.72f ? 1 : 0, it.main = c.style.appliance;
    if (it.variant == 1) it.w = rnd(c, 0.85f, 0.92f);
  } else if (cat == "stove") {
    set(0.6f, 0.6f, 0.6f, 0.6f, 0.9f, 0.9f);
    it.variant = v(2), it.main = c.style.appliance;
  } else if (cat == "counter") {
    it.w = c.rng.chance(0.5) ? 0.6f : 0.8f, it.d = 0.6f, it.h = 0.9f;
    it.variant = v(2), it.main = c.style.cabinet, it.second = c.style.counter_top;
  } else if (cat == "kitchen sink") {
    it.category = "sink";
    it.variant = 2;
    it.w = 0.8f, it.d = 0.6f, it.h = 0.9f;
    it.main = c.style.cabinet, it.second = c.style.counter_top;
  } else if (cat == "sink") {
    it.variant = v(2);
    set(0.5f, 0.7f, 0.45f, 0.5f, 0.82f, 0.88f);
    it.main = woodOrPainted(c, 0.5);
  } else if (cat == "toilet") {
    it.w = 0.42f, it.d = rnd(c, 0.66f, 0.72f), it.h = 0.8f;
    it.variant = v(2), it.main = kWhite, it.second = c.rng.chance(0.7) ? kWhite : namedPaint("black", c.rng);
  } else if (cat == "bathtub") {
    set(1.5f, 1.75f, 0.7f, 0.8f, 0.52f, 0.58f);
    it.variant = v(2), it.main = kWhite;
  } else if (cat == "shower") {
    it.w = it.d = rnd(c, 0.8f, 1.0f), it.h = 2.0f;
    it.main = kWhite;
  } else if (cat == "washing machine" || cat == "dryer") {
    it.w = 0.6f, it.d = 0.6f, it.h = rnd(c, 0.84f, 0.88f);
    it.variant = v(2), it.main = c.rng.chance(0.8) ? kWhite : c.style.appliance;
  } else if (cat == "plant") {
    it.variant = v(3);
    it.w = it.d = rnd(c, 0.4f, 0.6f), it.h = rnd(c, 0.7f, 1.6f);
    static const std::vector<std::pair<const char*, Vec3>> greens = {
        {"green", {0.18f, 0.45f, 0.16f}}, {"green", {0.30f, 0.55f, 0.22f}}, {"green", {0.12f, 0.35f, 0.2f}}};
    const auto& g = greens[std::size_t(c.rng.uniformInt(0, 2))];
    it.main = Paint{g.first, g.second, -1, 1.0f};
    static const std::vector<std::string> pots = {"orange", "white", "grey", "black", "brown"};
    it.second = namedPaint(c.rng.pick(pots), c.rng);
  } else if (cat == "lamp") {
    it.variant = v(2);
    it.w = it.d = rnd(c, 0.38f, 0.45f), it.h = rnd(c, 1.4f, 1.7f);
    static const std::vector<std::string> shades = {"white", "beige", "black", "white", "yellow"};
    it.main = c.rng.chance(0.7) ? namedPaint(c.rng.pick(shades), c.rng) : fabric(c);
    it.second = namedPaint(c.rng.chance(0.6) ? "black" : "grey", c.rng);
  } else if (cat == "rug") {
    it.variant = v(3);
    set(1.6f, 2.4f, 1.2f, 1.8f, 0.011f, 0.011f);
    if (it.variant == 1) it.d = it.w = rnd(c, 1.4f, 2.0f);
    it.main = fabric(c), it.second = c.rng.chance(0.5) ? namedPaint("beige", c.rng) : fabric(c);
  } else if (cat == "painting") {
    it.variant = v(2);
    set(0.6f, 1.2f, 0.04f, 0.04f, 0.45f, 0.8f);
    it.z0 = rnd(c, 1.25f, 1.45f);
    it.main = namedPaint(it.variant == 1 ? "blue" : c.rng.pick(furnitureColorNames()), c.rng);
    static const std::vector<std::string> frames = {"black", "brown", "white", "yellow"};
    it.second = namedPaint(c.rng.pick(frames), c.rng);
  } else if (cat == "mirror") {
    it.variant = 0;
    set(0.45f, 0.7f, 0.03f, 0.03f, 0.6f, 0.9f);
    it.z0 = rnd(c, 1.05f, 1.2f);
    static const std::vector<std::string> frames = {"black", "brown", "white", "yellow", "grey"};
    it.main = namedPaint(c.rng.pick(frames), c.rng);
  } else if (cat == "laundry basket") {
    it.w = it.d = rnd(c, 0.4f, 0.5f), it.h = rnd(c, 0.5f, 0.6f);
    static const std::vector<std::string> cols = {"beige", "white", "blue", "grey", "brown"};
    it.main = namedPaint(c.rng.pick(cols), c.rng), it.second = namedPaint("black", c.rng);
  } else if (cat == "shoe rack") {
    set(0.6f, 1.0f, 0.3f, 0.32f, 0.4f, 0.6f);
    it.main = woodOrPainted(c, 0.4);
  } else if (cat == "coat rack") {
    it.variant = v(2);
    if (it.variant == 1) set(0.7f, 1.0f, 0.22f, 0.24f, 1.65f, 1.75f);
    else it.w = it.d = 0.45f, it.h = rnd(c, 1.7f, 1.8f);
    it.main = woodOrPainted(c, 0.4);
  } else if (cat == "bench") {
    it.variant = v(2);
    set(0.9f, 1.3f, 0.35f, 0.4f, 0.44f, 0.48f);
    it.main = woodOrPainted(c, 0.3), it.second = fabric(c);
  }
  if (it.second.name.empty()) it.second = it.main;
  return it;
}

// Footprint against wall `side` (0 south, 1 east, 2 north, 3 west) at fraction t along it.
void onWall(const Ctx& c, Item& it, int side, float t) {
  const Rect& I = c.in;
  const float gap = 0.005f;
  it.quarter = side;
  Vec2 ctr;
  if (side == 0 || side == 2) {
    const float x = I.x0 + 0.5f * it.w + t * std::max(0.0f, I.width() - it.w);
    ctr = {x, side == 0 ? I.y0 + gap + 0.5f * it.d : I.y1 - gap - 0.5f * it.d};
  } else {
    const float y = I.y0 + 0.5f * it.w + t * std::max(0.0f, I.height() - it.w);
    ctr = {side == 3 ? I.x0 + gap + 0.5f * it.d : I.x1 - gap - 0.5f * it.d, y};
  }
  it.footprint = footprintAt(ctr, side, it.w, it.d);
}

bool inside(const Rect& in, const Rect& r) {
  const float e = 1e-4f;
  return r.x0 >= in.x0 - e && r.y0 >= in.y0 - e && r.x1 <= in.x1 + e && r.y1 <= in.y1 + e;
}

bool walkable(Ctx& c, const std::vector<Rect>& obstacles, std::size_t* reached_out = nullptr) {
  const RoomGrid g = roomGrid(c.in, obstacles, kPlacementRadius);
  if (c.seeds.empty()) return true;
  const auto seen = floodFrom(g, c.seeds[0]);
  if (seen.empty()) return false;
  for (const Vec2& s : c.seeds) {
    int i, j;
    if (!g.cellOf(s, i, j) || !seen[std::size_t(j) * g.nx + i]) return false;
  }
  std::size_t n = 0;
  for (auto v : seen) n += v;
  if (reached_out) *reached_out = n;
  // Pockets: cells the agent's own radius leaves free, away from everything reached.
  const RoomGrid a = roomGrid(c.in, obstacles, kAgentRadius);
  std::size_t pocket = 0;
  const std::size_t max_pocket = std::size_t(kMaxPocketArea / (kGridCell * kGridCell));
  for (int j = 0; j < a.ny; ++j)
    for (int i = 0; i < a.nx; ++i) {
      if (!a.free[std::size_t(j) * a.nx + i]) continue;
      int gi, gj;
      g.cellOf(a.center(i, j), gi, gj);
      bool near = false;
      for (int dj = -2; dj <= 2 && !near; ++dj)
        for (int di = -2; di <= 2 && !near; ++di) {
          const int x = gi + di, y = gj + dj;
          near = x >= 0 && y >= 0 && x < g.nx && y < g.ny && seen[std::size_t(y) * g.nx + x];
        }
      if (!near && ++pocket > max_pocket) return false;
    }
  return true;
}

// Valid: inside the room, clear of door zones, no 3D overlap, doors still connected and
// at least a third of the room still reachable.
bool tryAdd(Ctx& c, const Item& it) {
  if (!inside(c.in, it.footprint)) return false;
  const bool rug = it.category == "rug";
  if (!rug)
    for (const Rect& z : c.zones)
      if (z.overlaps(it.footprint, 1e-3f)) return false;
  for (const Item& o : c.items) {
    if ((o.category == "rug") != rug) continue;
    if (!o.footprint.overlaps(it.footprint, 2e-3f)) continue;
    if (it.z0 < o.top() - 2e-3f && o.z0 < it.top() - 2e-3f) return false;
  }
  if (it.obstacle()) {
    std::vector<Rect> obs;
    for (const Item& o : c.items)
      if (o.obstacle()) obs.push_back(o.footprint);
    obs.push_back(it.footprint);
    std::size_t reached = 0;
    if (!walkable(c, obs, &reached)) return false;
    if (!c.essential && c.base_free > 0 && reached * 3 < c.base_free) return false;
  }
  c.items.push_back(it);
  return true;
}

std::vector<int> allSides(Ctx& c) {
  std::vector<int> s = {0, 1, 2, 3};
  c.rng.shuffle(s);
  return s;
}

// Against some wall: random tries (a third at corners), then a scan.
Item* placeWall(Ctx& c, Item it, std::vector<int> sides = {}) {
  if (sides.empty()) sides = allSides(c);
  for (int k = 0; k < 20; ++k) {
    const int side = sides[std::size_t(c.rng.uniformInt(0, int(sides.size()) - 1))];
    const double u = c.rng.uniform();
    const float t = u < 0.17 ? 0.0f : u < 0.33 ? 1.0f : float(c.rng.uniform());
    onWall(c, it, side, t);
    if (tryAdd(c, it)) return &c.items.back();
  }
  for (int side : sides)
    for (int k = 0; k <= 16; ++k) {
      onWall(c, it, side, float(k) / 16.0f);
      if (tryAdd(c, it)) return &c.items.back();
    }
  return nullptr;
}

// A room's defining piece: narrower versions are tried when the full size does not fit.
Item* placeEssential(Ctx& c, Item it, float min_w) {
  for (int k = 0; k < 4; ++k) {
    if (Item* p = placeWall(c, it)) return p;
    if (it.w <= min_w + 1e-4f) break;
    it.w = std::max(min_w, it.w * 0.85f);
  }
  return nullptr;
}

Item* placeAt(Ctx& c, Item it, const Vec2& ctr, int quarter) {
  it.quarter = quarter & 3;
  it.footprint = footprintAt(ctr, it.quarter, it.w, it.d);
  if (tryAdd(c, it)) return &c.items.back();
  return nullptr;
}

// Free-standing near the room centre, long side along the room's long side.
Item* placeCenter(Ctx& c, Item it) {
  const Vec2 ctr = c.in.center();
  const int q = c.in.width() >= c.in.height() ? 0 : 1;
  for (int k = 0; k < 16; ++k) {
    const float j = 0.12f * float(k);
    const Vec2 off = k == 0 ? Vec2(0, 0) : Vec2(c.rng.uniform(-j, j), c.rng.uniform(-j, j));
    if (Item* p = placeAt(c, it, ctr + off, q)) return p;
  }
  return nullptr;
}

Vec2 centerOf(const Item& it) { return it.footprint.center(); }

// In front of `a` at `gap`; facing it (chairs at a desk) or the same way (a coffee table).
Item* placeInFront(Ctx& c, const Item& a, Item it, float gap, bool face) {
  const Vec2 f = frontDir(a.quarter);
  const Vec2 ctr = centerOf(a) + f * (0.5f * a.d + gap + 0.5f * it.d);
  return placeAt(c, it, ctr, face ? a.quarter + 2 : a.quarter);
}

// Beside `a` on the same wall (side -1 left, +1 right), backs aligned.
Item* placeBeside(Ctx& c, const Item& a, Item it, int side, float gap) {
  const Vec2 ctr = centerOf(a) + rightDir(a.quarter) * (side * (0.5f * a.w + gap + 0.5f * it.w)) +
                   frontDir(a.quarter) * (0.5f * (it.d - a.d));
  return placeAt(c, it, ctr, a.quarter);
}

// On the wall behind `a`, centred on it (a painting over a sofa, a mirror over a sink).
Item* placeAbove(Ctx& c, const Item& a, Item it) {
  const Vec2 ctr = centerOf(a) + frontDir(a.quarter) * (0.5f * (it.d - a.d));
  return placeAt(c, it, ctr, a.quarter);
}

// On the opposite wall, facing `a` (a tv across from the sofa).
Item* placeOpposite(Ctx& c, const Item& a, Item it) {
  const int side = (a.quarter + 2) & 3;
  const Vec2 ac = centerOf(a);
  const bool along_x = side == 0 || side == 2;
  const float span = along_x ? c.in.width() - it.w : c.in.height() - it.w;
  const float t0 = along_x ? (ac.x() - 0.5f * it.w - c.in.x0) : (ac.y() - 0.5f * it.w - c.in.y0);
  for (float dt : {0.0f, 0.3f, -0.3f, 0.6f, -0.6f}) {
    if (span <= 0) break;
    Item cand = it;
    onWall(c, cand, side, std::clamp((t0 + dt) / span, 0.0f, 1.0f));
    if (tryAdd(c, cand)) return &c.items.back();
  }
  return nullptr;
}

void placeHanging(Ctx& c, const std::string& cat, int count) {
  for (int i = 0; i < count; ++i) placeWall(c, make(c, cat));
}

void chairsAround(Ctx& c, const Item& table, int max_chairs) {
  const Vec2 ct = centerOf(table);
  const int q = table.quarter;
  const Vec2 f = frontDir(q), rt = rightDir(q);
  const int per_side = std::max(1, std::min(3, int(table.w / 0.62f)));
  Item proto = make(c, "chair");
  int placed = 0;
  for (int s : {1, -1})
    for (int k = 0; k < per_side && placed < max_chairs; ++k) {
      const float off = (float(k) - 0.5f * float(per_side - 1)) * (table.w / per_side);
      const Vec2 ctr = ct + rt * off + f * (s * (0.5f * table.d + 0.04f + 0.5f * proto.d));
      if (placeAt(c, proto, ctr, s > 0 ? q + 2 : q)) ++placed;
    }
  for (int s : {1, -1}) {
    if (placed >= max_chairs || table.w < 1.5f) break;
    const Vec2 ctr = ct + rt * (s * (0.5f * table.w + 0.04f + 0.5f * proto.d));
    if (placeAt(c, proto, ctr, s > 0 ? q + 1 : q + 3)) ++placed;
  }
}

// Units side by side along the longest free walls, from a corner.
void kitchenRun(Ctx& c) {
  std::vector<std::string> units;
  units.push_back("fridge");
  const float longest = std::max(c.in.width(), c.in.height());
  const int counters = std::max(2, std::min(5, int((longest - 1.8f) / 0.7f)));
  for (int i = 0; i < counters; ++i) units.push_back("counter");
  const int sink_at = 1 + c.rng.uniformInt(0, counters / 2);
  units.insert(units.begin() + sink_at, "kitchen sink");
  units.insert(units.begin() + std::min<int>(int(units.size()), sink_at + 2), "stove");
  if (c.rng.chance(0.5)) std::reverse(units.begin(), units.end());
  std::vector<int> sides = {0, 1, 2, 3};
  std::stable_sort(sides.begin(), sides.end(), [&](int a, int b) {
    const float la = (a & 1) ? c.in.height() : c.in.width(), lb = (b & 1) ? c.in.height() : c.in.width();
    return la > lb;
  });
  if (c.rng.chance(0.5) && std::abs(c.in.width() - c.in.height()) < 0.5f) std::swap(sides[0], sides[1]);
  std::size_t next = 0;
  std::vector<const Item*> counters_placed;
  for (int si = 0; si < 4 && next < units.size(); ++si) {
    const int side = sides[std::size_t(si)];
    const float len = (side & 1) ? c.in.height() : c.in.width();
    const bool reverse = c.rng.chance(0.5);
    float cursor = 0;
    while (next < units.size()) {
      Item it = make(c, units[next]);
      if (cursor + it.w > len + 1e-4f) break;
      const float t = len - it.w > 1e-4f ? cursor / (len - it.w) : 0.0f;
      onWall(c, it, side, reverse ? 1.0f - t : t);
      if (tryAdd(c, it)) {
        cursor += it.w;
        ++next;
      } else {
        cursor += 0.05f;
      }
    }
  }
  // A kitchen has a fridge and a stove even when no wall took the whole run.
  // Plain counters give way to it, last placed first.
  for (const char* must : {"fridge", "stove", "kitchen sink"}) {
    const std::string cat = std::string(must) == "kitchen sink" ? "sink" : must;
    auto has = [&] { return std::any_of(c.items.begin(), c.items.end(), [&](const Item& i) { return i.category == cat; }); };
    while (!has() && !placeWall(c, make(c, must))) {
      auto last = std::find_if(c.items.rbegin(), c.items.rend(), [](const Item& i) { return i.category == "counter"; });
      if (last == c.items.rend()) break;
      c.items.erase(std::next(last).base());
    }
  }
  // Wall cabinets over some counters.
  const std::size_t n = c.items.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (c.items[i].category != "counter" || !c.rng.chance(0.6)) continue;
    Item cab = make(c, "wall cabinet");
    cab.w = c.items[i].w;
    cab.z0 = 1.45f;
    const Item anchor = c.items[i];
    placeAbove(c, anchor, cab);
  }
}

void furnish(Ctx& c) {
  auto maybe = [&](double p) { return c.rng.chance(p); };
  switch (c.room.type) {
    case RoomType::kLivingRoom: {
      c.essential = true;
      const Item* sofa = placeEssential(c, make(c, "sofa"), 1.3f);
      c.essential = false;
      if (sofa) {
        const Item s = *sofa;
        const Item* table = maybe(0.9) ? placeInFront(c, s, make(c, "coffee table"), rnd(c, 0.35f, 0.5f), false) : nullptr;
        if (table && maybe(0.6)) {
          Item rug = make(c, "rug");
          placeAt(c, rug, centerOf(*table), table->quarter);
        }
        if (maybe(0.85)) {
          if (const Item* stand = placeOpposite(c, s, make(c, "tv stand"))) {
            Item tv = make(c, "tv");
            tv.w = std::min(tv.w, stand->w - 0.1f);
            tv.z0 = stand->top();
            placeAt(c, tv, centerOf(*stand), stand->quarter);
          }
        }
        if (maybe(0.8)) {
          Item art = make(c, "painting");
          art.z0 = std::max(art.z0, s.top() + 0.3f);
          placeAbove(c, s, art);
        }
        if (maybe(0.5)) placeBeside(c, s, make(c, "side table"), maybe(0.5) ? 1 : -1, 0.05f);
      }
      const int chairs = c.rng.uniformInt(0, 2);
      for (int i = 0; i < chairs; ++i) placeWall(c, make(c, "armchair"));
      if (maybe(0.6)) placeWall(c, make(c, "bookshelf"));
      if (maybe(0.8)) placeWall(c, make(c, "plant"));
      if (maybe(0.6)) placeWall(c, make(c, "lamp"));
      placeHanging(c, "painting", c.rng.uniformInt(0, 2));
      break;
    }
    case RoomType::kKitchen: {
      c.essential = true;
      kitchenRun(c);
      c.essential = false;
      if (c.in.area() > 11.0f && maybe(0.5)) {
        Item t = make(c, "dining table", 0);
        t.w = rnd(c, 1.0f, 1.3f), t.d = rnd(c, 0.7f, 0.8f);
        if (const Item* tp = placeCenter(c, t)) {
          const Item table = *tp;
          chairsAround(c, table, 2);
        }
      }
      if (maybe(0.4)) placeWall(c, make(c, "plant"));
      if (maybe(0.3)) placeHanging(c, "painting", 1);
      break;
    }
    case RoomType::kDiningRoom: {
      if (const Item* tp = placeCenter(c, make(c, "dining table"))) {
        const Item table = *tp;
        chairsAround(c, table, 6);
        if (maybe(0.4)) {
          Item rug = make(c, "rug");
          rug.w = table.w + 1.0f, rug.d = table.d + 1.0f;
          placeAt(c, rug, centerOf(table), table.quarter);
        }
      }
      if (maybe(0.7)) {
        if (const Item* cab = placeWall(c, make(c, "cabinet", c.rng.chance(0.5) ? 0 : 2))) {
          const Item cb = *cab;
          if (maybe(0.6)) {
            Item art = make(c, "painting");
            art.z0 = std::max(art.z0, cb.top() + 0.3f);
            placeAbove(c, cb, art);
          }
        }
      }
      placeHanging(c, "painting", c.rng.uniformInt(1, 2));
      if (maybe(0.6)) placeWall(c, make(c, "plant"));
      if (maybe(0.3)) placeWall(c, make(c, "lamp"));
      break;
    }
    case RoomType::kBedroom: {
      c.essential = true;
      Item bed = make(c, "bed");
      const Item* bp = nullptr;
      // Headboard against a wall, not in a corner first (room for nightstands).
      for (int k = 0; k < 12 && !bp; ++k) {
        onWall(c, bed, c.rng.uniformInt(0, 3), c.rng.uniform(0.3f, 0.7f));
        if (tryAdd(c, bed)) bp = &c.items.back();
      }
      if (!bp) bp = placeEssential(c, bed, 0.9f);
      c.essential = false;
      if (bp) {
        const Item b = *bp;
        for (int s : {-1, 1})
          if (maybe(0.85)) placeBeside(c, b, make(c, "nightstand"), s, 0.03f);
        if (maybe(0.6)) {
          Item art = make(c, "painting");
          art.z0 = std::max(art.z0, b.top() + 0.25f);
          placeAbove(c, b, art);
        }
        if (maybe(0.35)) placeInFront(c, b, make(c, "rug"), -0.6f, false);
      }
      if (maybe(0.9)) placeWall(c, make(c, "wardrobe"));
      if (maybe(0.5)) {
        if (const Item* dr = placeWall(c, make(c, "dresser"))) {
          const Item d = *dr;
          if (maybe(0.5)) {
            Item m = make(c, "mirror");
            m.z0 = d.top() + 0.15f;
            placeAbove(c, d, m);
          }
        }
      }
      if (maybe(0.3)) {
        if (const Item* dk = placeWall(c, make(c, "desk"))) {
          const Item d = *dk;
          placeInFront(c, d, make(c, "chair"), 0.03f, true);
        }
      }
      if (maybe(0.35)) placeWall(c, make(c, "plant"));
      if (maybe(0.3)) placeWall(c, make(c, "lamp"));
      if (maybe(0.4)) placeHanging(c, "painting", 1);
      break;
    }
    case RoomType::kBathroom: {
      c.essential = true;
      placeWall(c, make(c, "toilet"));
      c.essential = false;
      if (const Item* s = placeEssential(c, make(c, "sink"), 0.45f)) {
        const Item sk = *s;
        Item m = make(c, "mirror");
        m.z0 = sk.top() + 0.2f;
        placeAbove(c, sk, m);
      }
      const bool tub = std::min(c.in.width(), c.in.height()) > 1.9f && std::max(c.in.width(), c.in.height()) > 2.2f && maybe(0.6);
      Item wet = make(c, tub ? "bathtub" : "shower");
      // Tubs and showers go in a corner.
      const Item* wp = nullptr;
      for (int side : allSides(c)) {
        for (float t : {0.0f, 1.0f}) {
          onWall(c, wet, side, t);
          if (tryAdd(c, wet)) {
            wp = &c.items.back();
            break;
          }
        }
        if (wp) break;
      }
      if (!wp && tub) placeWall(c, make(c, "shower"));
      if (maybe(0.3)) placeWall(c, make(c, "washing machine"));
      if (maybe(0.3)) placeWall(c, make(c, "laundry basket"));
      if (maybe(0.3)) {  // a wall cabinet
        Item cab = make(c, "cabinet", 1);
        cab.z0 = 1.5f;
        placeWall(c, cab);
      }
      if (maybe(0.2)) placeWall(c, make(c, "plant"));
      break;
    }
    case RoomType::kToilet: {
      c.essential = true;
      placeWall(c, make(c, "toilet"));
      c.essential = false;
      if (maybe(0.85)) {
        Item s = make(c, "sink", 1);
        s.w = rnd(c, 0.45f, 0.55f), s.d = 0.4f;
        if (const Item* sp = placeWall(c, s)) {
          const Item sk = *sp;
          Item m = make(c, "mirror");
          m.z0 = sk.top() + 0.2f;
          m.w = std::min(m.w, 0.5f);
          placeAbove(c, sk, m);
        }
      }
      if (maybe(0.3)) placeHanging(c, "painting", 1);
      if (maybe(0.3)) placeWall(c, make(c, "plant"));
      break;
    }
    case RoomType::kOffice: {
      if (const Item* dk = placeWall(c, make(c, "desk"))) {
        const Item d = *dk;
        placeInFront(c, d, make(c, "office chair"), 0.03f, true);
      }
      const int shelves = c.rng.uniformInt(1, 2);
      for (int i = 0; i < shelves; ++i) placeWall(c, make(c, "bookshelf"));
      if (maybe(0.5)) placeWall(c, make(c, "cabinet", 2));
      if (maybe(0.3)) placeWall(c, make(c, "armchair"));
      if (maybe(0.6)) placeWall(c, make(c, "plant"));
      if (maybe(0.5)) placeWall(c, make(c, "lamp"));
      if (maybe(0.5)) placeHanging(c, "painting", 1);
      break;
    }
    case RoomType::kHallway: {
      placeHanging(c, "painting", c.rng.uniformInt(1, 3));
      if (maybe(0.5)) {
        Item p = make(c, "plant");
        p.w = p.d = 0.35f;
        placeWall(c, p);
      }
      if (maybe(0.4)) {
        Item t = make(c, "side table");
        t.w = rnd(c, 0.7f, 1.0f), t.d = 0.3f, t.variant = 0;
        placeWall(c, t);
      }
      if (maybe(0.3)) placeWall(c, make(c, "shoe rack"));
      if (maybe(0.3)) placeHanging(c, "mirror", 1);
      break;
    }
    case RoomType::kLaundryRoom: {
      if (const Item* wm = placeWall(c, make(c, "washing machine"))) {
        const Item w = *wm;
        if (maybe(0.8) && !placeBeside(c, w, make(c, "dryer"), maybe(0.5) ? 1 : -1, 0.02f)) placeWall(c, make(c, "dryer"));
      }
      if (maybe(0.5)) placeWall(c, make(c, "sink", 1));
      if (maybe(0.6)) placeWall(c, make(c, "shelf"));
      if (maybe(0.8)) placeWall(c, make(c, "laundry basket"));
      if (maybe(0.5)) {
        Item cab = make(c, "cabinet", 1);
        cab.z0 = 1.5f;
        placeWall(c, cab);
      }
      break;
    }
    case RoomType::kCloset: {
      const int shelves = c.rng.uniformInt(1, 3);
      for (int i = 0; i < shelves; ++i) placeWall(c, make(c, "shelf"));
      if (maybe(0.5)) placeWall(c, make(c, "wardrobe"));
      if (maybe(0.4)) placeWall(c, make(c, "laundry basket"));
      if (maybe(0.3)) placeHanging(c, "mirror", 1);
      break;
    }
    case RoomType::kEntryway: {
      if (maybe(0.9)) placeWall(c, make(c, "shoe rack"));
      if (maybe(0.8)) placeWall(c, make(c, "coat rack"));
      if (maybe(0.5)) placeWall(c, make(c, "bench"));
      if (maybe(0.6)) placeHanging(c, "mirror", 1);
      if (maybe(0.5)) placeWall(c, make(c, "plant"));
      if (maybe(0.3)) placeHanging(c, "painting", 1);
      break;
    }
    case RoomType::kStairs: break;
  }
}

}  // namespace

std::vector<Item> furnishRoom(const FloorPlan& plan, int room, const HouseStyle& style, Rng& rng) {
  const Room& r = plan.rooms[std::size_t(room)];
  Ctx c{plan, r, style, rng, r.interior, {}, {}, {}, 0};
  for (int di : r.doors) {
    const Door& d = plan.doors[std::size_t(di)];
    c.zones.push_back(d.clearZone(room, plan.wall_thickness, kDoorClearDepth, 0.1f));
    c.seeds.push_back(doorSeed(plan, d, room));
  }
  walkable(c, {}, &c.base_free);
  furnish(c);
  return c.items;
}

}  // namespace emnav::scenes
