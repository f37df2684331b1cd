// 8-bit RGB colours for drawn images (plans, graphs, rollout maps, semantic colour maps).
#pragma once

#include <algorithm>
#include <cstdint>

namespace emnav::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
  friend bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }
};

namespace colors {
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kGrey{128, 128, 128};
constexpr Rgb kLightGrey{210, 210, 210};
constexpr Rgb kRed{220, 40, 40};
constexpr Rgb kGreen{40, 170, 60};
constexpr Rgb kBlue{40, 90, 220};
constexpr Rgb kYellow{240, 200, 30};
constexpr Rgb kOrange{245, 130, 30};
constexpr Rgb kPurple{140, 60, 180};
constexpr Rgb kCyan{30, 180, 200};
}  // namespace colors

// Linear interpolation a -> b, t in [0, 1].
inline Rgb mix(const Rgb& a, const Rgb& b, float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  auto l = [t](std::uint8_t x, std::uint8_t y) { return std::uint8_t(float(x) + (float(y) - float(x)) * t + 0.5f); };
  return {l(a.r, b.r), l(a.g, b.g), l(a.b, b.b)};
}

// A stable, well-spread colour per id (same id -> same colour in every image and run);
// id 0 ("nothing") is black. Hue steps by the golden angle, saturation/value vary a little
// so that neighbouring ids stay distinguishable.
inline Rgb idColor(long long id) {
  if (id == 0) return colors::kBlack;
  unsigned long long h = static_cast<unsigned long long>(id) * 0x9E3779B97F4A7C15ull;
  h ^= h >> 29;
  const float hue = float(std::uint64_t(id) % 1000003ull) * 0.618033988749895f;
  const float hf = (hue - float(long(hue))) * 6.0f;
  const float s = 0.55f + 0.35f * float((h >> 8) & 0xFF) / 255.0f;
  const float v = 0.65f + 0.35f * float((h >> 16) & 0xFF) / 255.0f;
  const int i = int(hf) % 6;
  const float f = hf - float(int(hf));
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  float r = 0, g = 0, b = 0;
  switch (i) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  auto u8 = [](float x) { return std::uint8_t(std::clamp(x * 255.0f + 0.5f, 1.0f, 255.0f)); };
  return {u8(r), u8(g), u8(b)};  // never pure black, which means "nothing"
}

}  // namespace emnav::render
