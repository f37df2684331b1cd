#include "sim/rollout/gif_writer.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>

namespace emnav::sim {

namespace {

constexpr int kR = 6, kG = 7, kB = 6;  // 252 cube colours; indices 252..255 are greys

ColorMapObject* makePalette() {
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  if (!map) throw Error("gif: out of memory");
  for (int r = 0; r < kR; ++r)
    for (int g = 0; g < kG; ++g)
      for (int b = 0; b < kB; ++b) {
        GifColorType& c = map->Colors[(r * kG + g) * kB + b];
        c.Red = GifByteType(r * 255 / (kR - 1));
        c.Green = GifByteType(g * 255 / (kG - 1));
        c.Blue = GifByteType(b * 255 / (kB - 1));
      }
  const int greys[4] = {64, 96, 160, 192};
  for (int i = 0; i < 4; ++i)
    map->Colors[252 + i] = {GifByteType(greys[i]), GifByteType(greys[i]), GifByteType(greys[i])};
  return map;
}

int outputToString(GifFileType* gif, const GifByteType* data, int n) {
  static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), std::size_t(n));
  return n;
}

}  // namespace

int gifPaletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int qr = (r * (kR - 1) + 127) / 255, qg = (g * (kG - 1) + 127) / 255, qb = (b * (kB - 1) + 127) / 255;
  const int cube = (qr * kG + qg) * kB + qb;
  // Near-neutral colours: the nearest of the cube's greys or the 4 extra greys.
  if (std::max({r, g, b}) - std::min({r, g, b}) < 12) {
    const int v = (r + g + b) / 3;
    const int greys[4] = {64, 96, 160, 192};
    const int cr = cube;  // the cube's own value for comparison
    const int cube_v = (qr * 255 / (kR - 1) + qg * 255 / (kG - 1) + qb * 255 / (kB - 1)) / 3;
    int best = cr, err = std::abs(cube_v - v);
    for (int i = 0; i < 4; ++i)
      if (std::abs(greys[i] - v) < err) err = std::abs(greys[i] - v), best = 252 + i;
    return best;
  }
  return cube;
}

std::string encodeGif(const std::vector<render::ImageRGB>& frames, int delay_cs) {
  if (frames.empty()) throw Error("gif: no frames");
  const int w = frames[0].width, h = frames[0].height;
  std::string out;
  int err = 0;
  GifFileType* gif = EGifOpen(&out, outputToString, &err);
  if (!gif) throw Error(std::string("gif: ") + GifErrorString(err));
  ColorMapObject* palette = makePalette();
  auto fail = [&](const char* what) {
    int e = gif->Error;
    GifFreeMapObject(palette);
    EGifCloseFile(gif, nullptr);
    throw Error(std::string("gif: ") + what + ": " + GifErrorString(e));
  };
  EGifSetGifVersion(gif, true);
  if (EGifPutScreenDesc(gif, w, h, 8, 0, palette) == GIF_ERROR) fail("screen descriptor");
  // NETSCAPE2.0 application extension: loop forever.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR || EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif) == GIF_ERROR)
    fail("loop extension");
  std::vector<GifPixelType> line(static_cast<std::size_t>(w));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const render::ImageRGB& im = frames[f];
    if (im.width != w || im.height != h || im.channels != 3) {
      GifFreeMapObject(palette);
      EGifCloseFile(gif, nullptr);
      throw Error("gif: frame " + std::to_string(f) + " is " + std::to_string(im.width) + "x" +
                  std::to_string(im.height) + ", not " + std::to_string(w) + "x" + std::to_string(h));
    }
    const int d = f + 1 == frames.size() ? delay_cs * 3 : delay_cs;  // linger on the last frame
    const GifByteType gce[4] = {0, GifByteType(d & 0xFF), GifByteType((d >> 8) & 0xFF), 0};
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, gce) == GIF_ERROR) fail("graphics control");
    if (EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_ERROR) fail("image descriptor");
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = im.pixel(x, y);
        line[std::size_t(x)] = GifPixelType(gifPaletteIndex(p[0], p[1], p[2]));
      }
      if (EGifPutLine(gif, line.data(), w) == GIF_ERROR) fail("image data");
    }
  }
  GifFreeMapObject(palette);
  if (EGifCloseFile(gif, &err) == GIF_ERROR) throw Error(std::string("gif: ") + GifErrorString(err));
  return out;
}

void writeGif(const std::filesystem::path& path, const std::vector<render::ImageRGB>& frames, int delay_cs) {
  try {
    writeFileAtomic(path, encodeGif(frames, delay_cs));
  } catch (const Error& e) {
    throw Error(path.string(), e.what());
  }
}

}  // namespace emnav::sim
