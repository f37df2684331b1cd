// A plain image buffer: row-major, top row first, interleaved channels.
#pragma once

#include <cstdint>
#include <vector>

namespace emnav::render {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, int c = 1, T fill = T()) : width(w), height(h), channels(c), data(std::size_t(w) * h * c, fill) {}
  T* pixel(int x, int y) { return data.data() + (std::size_t(y) * width + x) * channels; }
  const T* pixel(int x, int y) const { return data.data() + (std::size_t(y) * width + x) * channels; }
  T& at(int x, int y, int c = 0) { return pixel(x, y)[c]; }
  const T& at(int x, int y, int c = 0) const { return pixel(x, y)[c]; }
  bool empty() const { return data.empty(); }
};

using ImageRGB = Image<std::uint8_t>;   // 3 channels, sRGB
using ImageF = Image<float>;            // 1 channel
using ImageI = Image<std::int32_t>;     // 1 channel
using ImageU16 = Image<std::uint16_t>;  // 1 channel (16-bit PNGs: depth, raw ids)

}  // namespace emnav::render
