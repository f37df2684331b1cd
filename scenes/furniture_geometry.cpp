#include "scenes/furniture_geometry.h"

#include "scenes/furniture_parts.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace emnav::scenes {

using assets::Vec3;

namespace {
Paint fixedPaint(const char* name, float r, float g, float b) { return Paint{name, Vec3(r, g, b), -1, 1.0f}; }
}  // namespace

const Paint kWhite = fixedPaint("white", 0.93f, 0.93f, 0.92f);

namespace {
// Paints of parts that look the same in every house: screens, chrome, glass, soil, water.
const Paint kBlackP = fixedPaint("black", 0.08f, 0.08f, 0.09f);
const Paint kMetal = fixedPaint("grey", 0.62f, 0.63f, 0.65f);
const Paint kDark = fixedPaint("black", 0.18f, 0.18f, 0.19f);
const Paint kScreen = fixedPaint("black", 0.05f, 0.07f, 0.11f);
const Paint kGlass = fixedPaint("silver", 0.76f, 0.83f, 0.88f);
const Paint kSoil = fixedPaint("brown", 0.25f, 0.17f, 0.10f);
const Paint kWater = fixedPaint("white", 0.80f, 0.86f, 0.90f);
}  // namespace

namespace {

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

// Sofa and armchair: feet, a base, a back, arms and seat (and back) cushions.
void seating(const Item& it, Parts& p, bool armchair) {
  Rng r(it.seed);
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const float arm = it.variant == 1 ? 0.09f : 0.17f;
  const float arm_h = it.variant == 2 ? 0.56f : 0.64f;
  const float seat = 0.44f, base = 0.1f;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) p.cyl(sx * (hw - 0.06f), sy * (hd - 0.06f), 0, 0.025f, base, it.second, 8);
  p.box(-hw, -hd, base, hw, hd, seat - 0.1f, M);
  p.box(-hw, -hd, base, hw, -hd + 0.2f, h, M);
  for (int sx : {-1, 1}) p.box(sx > 0 ? hw - arm : -hw, -hd + 0.2f, base, sx > 0 ? hw : -hw + arm, hd, arm_h, M);
  const int n = armchair ? 1 : (w > 1.95f ? 3 : 2);
  const float x0 = -hw + arm, cw = (w - 2 * arm) / n;
  for (int i = 0; i < n; ++i) {
    p.box(x0 + i * cw + 0.005f, -hd + 0.2f, seat - 0.1f, x0 + (i + 1) * cw - 0.005f, hd - 0.02f, seat + 0.04f, M);
    if (it.variant != 1)
      p.box(x0 + i * cw + 0.01f, -hd + 0.2f, seat + 0.04f, x0 + (i + 1) * cw - 0.01f, -hd + 0.34f, h - 0.04f, M);
  }
  if (!armchair && r.chance(0.7)) {  // cushions in an accent colour
    for (int sx : {-1, 1})
      p.box(sx * (hw - arm - 0.22f) - 0.18f, -hd + 0.34f, seat + 0.04f, sx * (hw - arm - 0.22f) + 0.18f, -hd + 0.46f,
            std::min(h, seat + 0.36f), it.accent);
  }
}

enum class TableKind { kCoffee, kDining, kSide };

// Coffee, dining and side tables: a round top on a pedestal (variant 1) or a top on legs.
void table(const Item& it, Parts& p, TableKind kind) {
  Rng r(it.seed);
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const Paint& S = it.second;
  const float th = kind == TableKind::kDining ? 0.04f : 0.035f;
  if (it.variant == 1) {  // round on a pedestal
    const float rad = std::min(hw, hd);
    p.cyl(0, 0, h - th, rad, th, M, 28);
    p.cyl(0, 0, 0.0f, 0.06f, h - th, S, 12);
    p.cyl(0, 0, 0.0f, std::min(0.3f, 0.6f * rad), 0.03f, S, 16);
  } else {
    p.box(-hw, -hd, h - th, hw, hd, h, M);
    const float leg = kind == TableKind::kDining ? 0.065f : 0.045f;
    legs4(p, hw, hd, 0.05f, leg, h - th, it.variant == 2 ? S : M);
    if (kind == TableKind::kCoffee && it.variant == 2)
      p.box(-hw + 0.06f, -hd + 0.06f, 0.1f, hw - 0.06f, hd - 0.06f, 0.13f, M);
    if (kind == TableKind::kDining && it.variant == 2) p.box(-hw + 0.07f, -0.03f, 0.12f, hw - 0.07f, 0.03f, 0.18f, S);
    if (kind == TableKind::kSide && r.chance(0.4)) tableLamp(p, 0, 0, h, it.accent);
  }
}

// Bookshelf (closed sides and back, books) and open shelf (corner posts, folded clothes
// and boxes).
void shelving(const Item& it, Parts& p, bool open) {
  Rng r(it.seed);
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const float s = 0.02f;
  const int shelves = std::max(3, int((h - 0.1f) / 0.36f));
  if (open) {
    for (int sx : {-1, 1})
      for (int sy : {-1, 1})
        p.box(sx * hw - (sx > 0 ? 0.03f : 0), sy * hd - (sy > 0 ? 0.03f : 0), 0, sx * hw + (sx < 0 ? 0.03f : 0),
              sy * hd + (sy < 0 ? 0.03f : 0), h, it.second);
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
}

// A kitchen counter unit: plinth, carcass, worktop, doors or drawers; with a basin and a tap
// for the kitchen sink (sink variant 2).
void counterUnit(const Item& it, Parts& p, bool sink) {
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const float top = h - 0.04f;
  p.box(-hw, -hd, 0, hw, hd - 0.06f, 0.1f, kDark);
  p.box(-hw, -hd, 0.1f, hw, hd - 0.03f, top, M);
  p.box(-hw, -hd, top, hw, hd, h, it.second);
  if (it.variant == 1 && !sink)
    fronts(p, -hw + 0.01f, hw - 0.01f, 0.11f, top - 0.01f, hd - 0.01f, 1, 3, M, it.accent, true);
  else
    fronts(p, -hw + 0.01f, hw - 0.01f, 0.11f, top - 0.01f, hd - 0.01f, w > 0.7f ? 2 : 1, 1, M, it.accent, false);
  if (sink) {
    p.box(-hw + 0.08f, -hd + 0.1f, h, hw - 0.08f, hd - 0.08f, h + 0.005f, kMetal);
    p.box(-hw + 0.11f, -hd + 0.13f, h + 0.005f, hw - 0.11f, hd - 0.11f, h + 0.006f, kDark);
    p.cyl(0, -hd + 0.06f, h, 0.02f, 0.3f, kMetal, 10);
    p.box(-0.015f, -hd + 0.05f, h + 0.28f, 0.015f, -hd + 0.22f, h + 0.31f, kMetal);
  }
}

// Washing machine and dryer: a box with a control strip, a knob and a round door.
void laundryMachine(const Item& it, Parts& p, bool dryer) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  p.box(-hw, -hd, 0, hw, hd - 0.01f, h, it.main);
  p.box(-hw + 0.02f, hd - 0.01f, h - 0.13f, hw - 0.02f, hd, h - 0.02f, it.variant == 1 ? kDark : kMetal);
  p.cylFront(hw - 0.12f, h - 0.075f, hd, hd + 0.02f, 0.03f, kWhite, 12);
  const float dz = 0.42f;
  p.cylFront(0, dz, hd - 0.01f, hd + 0.03f, 0.2f, dryer ? kWhite : kMetal, 24);
  p.cylFront(0, dz, hd + 0.03f, hd + 0.035f, 0.15f, dryer ? kMetal : kScreen, 24);
}

}  // namespace

void buildBed(const Item& it, Parts& p) {
  const float w = it.w, d = it.d, h = it.h, hw = 0.5f * w, hd = 0.5f * d;
  const Paint& M = it.main;
  const float leg = 0.12f, frame = 0.36f, matt = 0.56f, head = 0.07f;
  legs4(p, hw, hd, 0.05f, 0.07f, leg, M);
  p.box(-hw, -hd + head, leg, hw, hd, frame, M);
  const float blanket_y = -hd + head + 0.34f * (d - head);
  p.box(-hw + 0.03f, -hd + head, frame, hw - 0.03f, blanket_y, matt, kWhite);
  p.box(-hw + 0.01f, blanket_y, frame - 0.04f, hw - 0.01f, hd - 0.01f, matt + 0.03f, it.second);
  const int n = w > 1.25f ? 2 : 1;
  const float pw = std::min(0.62f, (w - 0.16f) / n - 0.06f);
  for (int i = 0; i < n; ++i) {
    const float cx = -hw + (i + 0.5f) * w / n;
    p.box(cx - pw / 2, -hd + head + 0.04f, matt, cx + pw / 2, -hd + head + 0.38f, matt + 0.13f, kWhite);
  }
  if (it.variant == 2) {
    for (int sx : {-1, 1}) p.cyl(sx * (hw - 0.04f), -hd + 0.04f, 0, 0.04f, h + 0.08f, M, 12);
    p.box(-hw + 0.06f, -hd, 0.3f, hw - 0.06f, -hd + head, h, it.accent);
  } else {
    p.box(-hw, -hd, 0, hw, -hd + head, h, M);
    if (it.variant == 1) p.box(-hw, hd - 0.05f, 0, hw, hd, 0.58f, M);
  }
}

void buildNightstand(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float d = it.d, h = it.h, hw = 0.5f * it.w, hd = 0.5f * d;
  const Paint& M = it.main;
  if (it.variant == 1) {
    legs4(p, hw, hd, 0.03f, 0.04f, 0.2f, M);
    p.box(-hw, -hd, 0.2f, hw, hd - 0.02f, h, M);
    fronts(p, -hw + 0.02f, hw - 0.02f, 0.22f + 0.5f * (h - 0.2f), h - 0.02f, hd, 1, 1, M, it.accent, true);
  } else {
    p.box(-hw, -hd, 0, hw, hd - 0.02f, h, M);
    fronts(p, -hw + 0.02f, hw - 0.02f, 0.05f, h - 0.03f, hd, 1, 2, M, it.accent, true);
  }
  if (r.chance(0.6)) tableLamp(p, 0, -0.05f * d, h, kWhite);
}

void buildWardrobe(const Item& it, Parts& p) {
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const int doors = w > 1.4f ? 3 : 2;
  p.box(-hw, -hd, 0, hw, hd - 0.02f, 0.08f, it.variant == 1 ? kDark : M);
  p.box(-hw, -hd, 0.08f, hw, hd - 0.02f, h - (it.variant == 2 ? 0.06f : 0.0f), M);
  if (it.variant == 2) p.box(-hw - 0.0f, -hd, h - 0.06f, hw, hd, h, M);  // crown
  fronts(p, -hw + 0.02f, hw - 0.02f, 0.1f, h - 0.1f, hd, doors, 1, M, it.accent, false);
  if (it.variant == 1) p.box(-hw + 0.05f, hd, 0.35f, -hw + w / doors - 0.05f, hd + 0.005f, h - 0.3f, kGlass);
}

void buildDresser(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const int rows = it.variant == 1 ? 4 : 3;
  const float base = it.variant == 2 ? 0.15f : 0.05f;
  if (it.variant == 2)
    legs4(p, hw, hd, 0.04f, 0.05f, base, M);
  else
    p.box(-hw + 0.02f, -hd, 0, hw - 0.02f, hd - 0.04f, base, kDark);
  p.box(-hw, -hd, base, hw, hd - 0.02f, h, M);
  fronts(p, -hw + 0.02f, hw - 0.02f, base + 0.02f, h - 0.03f, hd, it.variant == 0 ? 2 : 1, rows, M, it.accent, true);
}

void buildDesk(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const Paint& S = it.second;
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
    fronts(p, hw - 0.44f, hw - 0.03f, 0.03f, top - 0.02f, hd - 0.005f, 1, 3, M, it.accent, true);
  }
  if (r.chance(0.7)) {  // a monitor on a stand
    const float mw = std::min(0.6f, 0.5f * w);
    p.box(-0.1f, -hd + 0.08f, h, 0.1f, -hd + 0.25f, h + 0.02f, kDark);
    p.box(-0.02f, -hd + 0.12f, h + 0.02f, 0.02f, -hd + 0.15f, h + 0.14f, kDark);
    p.box(-mw / 2, -hd + 0.15f, h + 0.1f, mw / 2, -hd + 0.18f, h + 0.45f, kBlackP);
    p.box(-mw / 2 + 0.015f, -hd + 0.18f, h + 0.115f, mw / 2 - 0.015f, -hd + 0.185f, h + 0.435f, kScreen);
  }
}

void buildChair(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const Paint& S = it.second;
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
    for (int sx : {-1, 1})
      p.box(sx > 0 ? hw - 0.03f : -hw, -hd + 0.1f, seat + 0.16f, sx > 0 ? hw : -hw + 0.03f, hd - 0.1f, seat + 0.19f,
            kDark);
  } else {
    legs4(p, hw, hd, 0.03f, 0.035f, seat - 0.04f, S);
    p.box(-hw, -hd, seat - 0.04f, hw, hd, seat, M);
    if (it.variant == 0) {
      p.box(-hw + 0.01f, -hd, seat, hw - 0.01f, -hd + 0.035f, h, M);
    } else {
      for (int sx : {-1, 1})
        p.box(sx * hw - (sx > 0 ? 0.035f : 0.0f), -hd, seat, sx * hw + (sx < 0 ? 0.035f : 0.0f), -hd + 0.035f, h, S);
      p.box(-hw, -hd, h - 0.08f, hw, -hd + 0.035f, h, S);
      for (float x : {-0.1f, 0.0f, 0.1f}) p.box(x - 0.015f, -hd + 0.005f, seat, x + 0.015f, -hd + 0.03f, h - 0.08f, S);
    }
  }
}

void buildSofa(const Item& it, Parts& p) { seating(it, p, false); }
void buildArmchair(const Item& it, Parts& p) { seating(it, p, true); }
void buildCoffeeTable(const Item& it, Parts& p) { table(it, p, TableKind::kCoffee); }
void buildDiningTable(const Item& it, Parts& p) { table(it, p, TableKind::kDining); }
void buildSideTable(const Item& it, Parts& p) { table(it, p, TableKind::kSide); }

void buildTvStand(const Item& it, Parts& p) {
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const float base = it.variant == 1 ? 0.12f : 0.03f;
  if (it.variant == 1) legs4(p, hw, hd, 0.05f, 0.04f, base, kDark);
  p.box(-hw, -hd, base, hw, hd - 0.01f, h, M);
  const int cells = w > 1.5f ? 3 : 2;
  const float cw = (w - 0.06f) / cells;
  for (int i = 0; i < cells; ++i) {
    const float a = -hw + 0.03f + i * cw + 0.015f, b = -hw + 0.03f + (i + 1) * cw - 0.015f;
    p.box(a, hd - 0.01f, base + 0.04f, b, hd, h - 0.04f, i == 1 ? kDark : M);
  }
}

void buildTv(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  p.box(-0.18f, -hd, 0, 0.18f, hd, 0.02f, kDark);
  p.box(-0.03f, -0.02f, 0.02f, 0.03f, 0.02f, 0.1f, kDark);
  p.box(-hw, -0.03f, 0.08f, hw, 0.02f, h, kBlackP);
  p.box(-hw + 0.02f, 0.02f, 0.1f, hw - 0.02f, 0.025f, h - 0.02f, kScreen);
}

void buildBookshelf(const Item& it, Parts& p) { shelving(it, p, false); }
void buildShelf(const Item& it, Parts& p) { shelving(it, p, true); }

void buildCabinet(const Item& it, Parts& p) {
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const Paint& A = it.accent;
  if (it.variant == 1) {  // wall cabinet (kitchen, bathroom)
    p.box(-hw, -hd, 0, hw, hd - 0.02f, h, M);
    fronts(p, -hw + 0.01f, hw - 0.01f, 0.01f, h - 0.01f, hd, w > 0.7f ? 2 : 1, 1, M, A, false);
  } else {
    const float base = it.variant == 2 ? 0.03f : 0.14f;
    if (it.variant == 2)
      p.box(-hw, -hd, 0, hw, hd - 0.02f, base, kDark);
    else
      legs4(p, hw, hd, 0.05f, 0.04f, base, it.second);
    p.box(-hw, -hd, base, hw, hd - 0.02f, h, M);
    fronts(p, -hw + 0.02f, hw - 0.02f, base + 0.02f, h - 0.03f, hd, std::max(2, int(w / 0.45f)), 1, M, A, false);
  }
}

void buildFridge(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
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
}

void buildStove(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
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
  for (int i = 0; i < 4; ++i)
    p.box(-0.2f + i * 0.13f - 0.015f, hd, h - 0.12f, -0.2f + i * 0.13f + 0.015f, hd + 0.02f, h - 0.09f, kDark);
}

void buildCounter(const Item& it, Parts& p) { counterUnit(it, p, false); }

void buildSink(const Item& it, Parts& p) {
  if (it.variant == 2) return counterUnit(it, p, true);  // kitchen sink
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const float top = h;
  if (it.variant == 0) {  // vanity
    p.box(-hw, -hd, 0, hw, hd - 0.02f, top - 0.05f, it.main);
    fronts(p, -hw + 0.02f, hw - 0.02f, 0.05f, top - 0.08f, hd, 2, 1, it.main, kMetal, false);
    p.box(-hw, -hd, top - 0.05f, hw, hd, top, kWhite);
  } else {  // pedestal
    p.cyl(0, -0.03f, 0, 0.08f, top - 0.1f, kWhite, 14, 0.1f);
    p.box(-hw, -hd, top - 0.14f, hw, hd, top, kWhite);
  }
  p.cyl(0, 0.02f, top, std::min(0.2f, hw - 0.05f), 0.06f, kWhite, 20);
  p.cyl(0, 0.02f, top + 0.06f, std::min(0.17f, hw - 0.08f), 0.002f, kWater, 20);
  p.cyl(0, -hd + 0.05f, top, 0.018f, 0.2f, kMetal, 10);
  p.box(-0.012f, -hd + 0.04f, top + 0.18f, 0.012f, -hd + 0.16f, top + 0.2f, kMetal);
}

void buildToilet(const Item& it, Parts& p) {
  const float hd = 0.5f * it.d;
  const Paint& M = it.main;
  p.box(-0.19f, -hd, 0.38f, 0.19f, -hd + 0.19f, 0.78f, M);
  p.box(-0.05f, -hd + 0.05f, 0.78f, 0.05f, -hd + 0.12f, 0.79f, kMetal);
  const float by = -hd + 0.19f + 0.19f;
  p.box(-0.12f, -hd + 0.12f, 0.0f, 0.12f, by, 0.38f, M);
  p.cyl(0, by, 0, 0.13f, 0.38f, M, 18, 0.19f);
  p.cyl(0, by, 0.38f, 0.2f, 0.03f, it.second, 18);
  if (it.variant == 1) p.box(-0.19f, -hd + 0.19f, 0.41f, 0.19f, -hd + 0.22f, 0.8f, it.second);  // lid up
}

void buildBathtub(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const float lift = it.variant == 1 ? 0.12f : 0.0f;
  if (it.variant == 1)
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) p.cyl(sx * (hw - 0.12f), sy * (hd - 0.1f), 0, 0.04f, lift, kMetal, 8);
  p.box(-hw, -hd, lift, hw, hd, h, it.main);
  p.box(-hw + 0.08f, -hd + 0.08f, h, hw - 0.08f, hd - 0.08f, h + 0.004f, kWater);
  p.cyl(-hw + 0.05f, 0, h, 0.02f, 0.2f, kMetal, 10);
  p.box(-hw + 0.04f, -0.015f, h + 0.18f, -hw + 0.2f, 0.015f, h + 0.21f, kMetal);
}

void buildShower(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  p.box(-hw, -hd, 0, hw, hd, 0.08f, it.main);
  p.box(-hw + 0.05f, -hd + 0.05f, 0.08f, hw - 0.05f, hd - 0.05f, 0.085f, kWater);
  // Glass on the open sides: a fixed front half and one side.
  p.box(-hw, hd - 0.015f, 0.08f, 0.0f, hd, h, kGlass);
  p.box(hw - 0.015f, -hd, 0.08f, hw, hd, h, kGlass);
  p.box(-hw, hd - 0.03f, h - 0.03f, hw, hd, h, kMetal);
  p.cyl(-hw + 0.1f, -hd + 0.05f, 0.8f, 0.015f, 1.2f, kMetal, 8);
  p.cyl(-hw + 0.1f, -hd + 0.2f, 1.95f, 0.09f, 0.03f, kMetal, 16);
}

void buildWashingMachine(const Item& it, Parts& p) { laundryMachine(it, p, false); }
void buildDryer(const Item& it, Parts& p) { laundryMachine(it, p, true); }

void buildPlant(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const float pr = std::min(hw, hd) * 0.6f, ph = std::min(0.4f, 0.35f * h);
  p.cyl(0, 0, 0, pr * 0.75f, ph, it.second, 16, pr);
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
}

void buildLamp(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  const Paint& S = it.second;
  p.cyl(0, 0, 0, 0.15f, 0.03f, S, 16);
  p.cyl(0, 0, 0.03f, 0.015f, h - 0.35f, S, 8);
  if (it.variant == 1)
    p.cyl(0, 0, h - 0.36f, std::min(hw, hd), 0.36f, M, 18, std::min(hw, hd));
  else
    p.cyl(0, 0, h - 0.34f, std::min(hw, hd), 0.34f, M, 18, std::min(hw, hd) * 0.6f);
}

void buildRug(const Item& it, Parts& p) {
  const float d = it.d, hw = 0.5f * it.w, hd = 0.5f * d;
  const Paint& M = it.main;
  const Paint& S = it.second;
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
}

void buildPainting(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float w = it.w, h = it.h, hw = 0.5f * w, hd = 0.5f * it.d;
  p.box(-hw, -hd, 0, hw, hd, h, it.second);
  p.box(-hw + 0.04f, hd, 0.04f, hw - 0.04f, hd + 0.003f, h - 0.04f, it.main);
  if (it.variant == 1) {  // landscape: sky, ground, sun
    p.box(-hw + 0.04f, hd + 0.003f, 0.04f, hw - 0.04f, hd + 0.005f, 0.4f * h, fixedPaint("green", 0.25f, 0.5f, 0.25f));
    p.cylFront(0.25f * w, 0.7f * h, hd + 0.003f, hd + 0.006f, 0.08f * h, fixedPaint("yellow", 0.95f, 0.8f, 0.2f), 16);
  } else {  // abstract blocks
    for (int i = 0; i < 3; ++i) {
      const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.05f);
      const float bx = r.uniform(-hw + 0.06f, 0.0f), bz = r.uniform(0.06f, 0.5f * h);
      p.box(bx, hd + 0.003f, bz, bx + r.uniform(0.1f, hw), hd + 0.005f + 0.001f * i, bz + r.uniform(0.08f, 0.4f * h),
            col);
    }
  }
}

void buildMirror(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  p.box(-hw, -hd, 0, hw, hd, h, it.main);
  p.box(-hw + 0.03f, hd, 0.03f, hw - 0.03f, hd + 0.003f, h - 0.03f, kGlass);
}

void buildLaundryBasket(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  p.cyl(0, 0, 0, std::min(hw, hd) * 0.85f, h, it.main, 16, std::min(hw, hd));
  p.cyl(0, 0, h - 0.1f, std::min(hw, hd) * 0.9f, 0.101f, it.second, 16, std::min(hw, hd) * 0.92f);
}

void buildShoeRack(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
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
}

void buildCoatRack(const Item& it, Parts& p) {
  Rng r(it.seed);
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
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
      p.box(dir.x() * 0.12f - 0.015f, dir.y() * 0.12f - 0.015f, h - 0.15f, dir.x() * 0.12f + 0.015f,
            dir.y() * 0.12f + 0.015f, h - 0.12f, M);
    }
    const Paint col = namedPaint(r.pick(furnitureColorNames()), r, 0.05f);
    p.box(-0.15f, 0.02f, h - 0.85f, 0.15f, 0.14f, h - 0.14f, col);
  }
}

void buildBench(const Item& it, Parts& p) {
  const float h = it.h, hw = 0.5f * it.w, hd = 0.5f * it.d;
  const Paint& M = it.main;
  if (it.variant == 1) {
    p.box(-hw, -hd, 0, hw, hd, h - 0.06f, M);
    p.box(-hw + 0.02f, -hd + 0.02f, h - 0.06f, hw - 0.02f, hd - 0.02f, h, it.second);
  } else {
    p.box(-hw, -hd, h - 0.05f, hw, hd, h, M);
    for (int sx : {-1, 1})
      p.box(sx * (hw - 0.06f) - 0.025f, -hd + 0.03f, 0, sx * (hw - 0.06f) + 0.025f, hd - 0.03f, h - 0.05f, M);
  }
}

}  // namespace emnav::scenes
