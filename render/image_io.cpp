#include "render/image_io.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "render/color.h"

#include <png.h>
#include <stb_image.h>

#include <cmath>
#include <cstring>

namespace emnav::render {
namespace {

void pngError(png_structp png, png_const_charp msg) {
  auto* what = static_cast<std::string*>(png_get_error_ptr(png));
  if (what) *what = msg;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}
void pngWrite(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void pngFlush(png_structp) {}

// rows: height pointers to big-endian rows already in PNG byte order.
std::string encode(int width, int height, int bit_depth, int color_type, const std::vector<png_bytep>& rows) {
  if (width <= 0 || height <= 0) throw Error("png", "cannot encode an empty image");
  std::string out, err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
  if (!png) throw Error("png", "cannot create a libpng writer");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("png", "encoding failed: " + err);
  }
  png_set_write_fn(png, &out, pngWrite, pngFlush);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

ImageU16 encodeDepth(const ImageF& d) {
  ImageU16 out(d.width, d.height, 1, 0);
  for (std::size_t i = 0; i < d.data.size(); ++i) {
    const float m = d.data[i];
    if (!(m > 0.0f) || !std::isfinite(m)) continue;
    out.data[i] = std::uint16_t(std::min(65535.0f, std::round(m * kDepthUnitsPerMetre)));
  }
  return out;
}

ImageF decodeDepth(const ImageU16& u) {
  ImageF out(u.width, u.height, 1, 0.0f);
  for (std::size_t i = 0; i < u.data.size(); ++i) out.data[i] = float(u.data[i]) / kDepthUnitsPerMetre;
  return out;
}

std::string encodePngRGB(const ImageRGB& img) {
  if (img.channels != 3) throw Error("png", "RGB image must have 3 channels, has " + std::to_string(img.channels));
  std::vector<png_bytep> rows(std::size_t(img.height));
  for (int y = 0; y < img.height; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(img.pixel(0, y));
  return encode(img.width, img.height, 8, PNG_COLOR_TYPE_RGB, rows);
}

std::string encodePngGray16(const ImageU16& img) {
  if (img.channels != 1) throw Error("png", "16-bit grey image must have 1 channel");
  // PNG stores 16-bit samples big-endian.
  std::vector<std::uint8_t> be(img.data.size() * 2);
  for (std::size_t i = 0; i < img.data.size(); ++i) {
    be[2 * i] = std::uint8_t(img.data[i] >> 8);
    be[2 * i + 1] = std::uint8_t(img.data[i] & 0xFF);
  }
  std::vector<png_bytep> rows(std::size_t(img.height));
  for (int y = 0; y < img.height; ++y) rows[std::size_t(y)] = be.data() + std::size_t(y) * img.width * 2;
  return encode(img.width, img.height, 16, PNG_COLOR_TYPE_GRAY, rows);
}

void writePngRGB(const std::filesystem::path& path, const ImageRGB& img) {
  try {
    writeFileAtomic(path, encodePngRGB(img));
  } catch (const Error& e) {
    throw Error(path.string(), e.what());
  }
}

void writePngGray16(const std::filesystem::path& path, const ImageU16& img) {
  try {
    writeFileAtomic(path, encodePngGray16(img));
  } catch (const Error& e) {
    throw Error(path.string(), e.what());
  }
}

void writeDepthPng(const std::filesystem::path& path, const ImageF& depth_m) {
  writePngGray16(path, encodeDepth(depth_m));
}

ImageRGB colorizeIds(const ImageI& ids) {
  ImageRGB out(ids.width, ids.height, 3, 0);
  int last_id = 0;
  Rgb last = idColor(0);
  for (std::size_t i = 0; i < ids.data.size(); ++i) {
    if (ids.data[i] != last_id) last_id = ids.data[i], last = idColor(last_id);
    out.data[3 * i] = last.r, out.data[3 * i + 1] = last.g, out.data[3 * i + 2] = last.b;
  }
  return out;
}

void writeSemanticPng(const std::filesystem::path& path, const ImageI& ids) { writePngRGB(path, colorizeIds(ids)); }

void writeIdPng16(const std::filesystem::path& path, const ImageI& ids) {
  ImageU16 u(ids.width, ids.height, 1, 0);
  for (std::size_t i = 0; i < ids.data.size(); ++i) {
    const int v = ids.data[i];
    if (v < 0 || v > 65535)
      throw Error(path.string(), "id " + std::to_string(v) + " does not fit a 16-bit PNG (0..65535)");
    u.data[i] = std::uint16_t(v);
  }
  writePngGray16(path, u);
}

ImageRGB readPngRGB(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  int w = 0, h = 0, n = 0;
  stbi_uc* px = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h, &n, 3);
  if (!px) throw Error(path.string(), std::string("cannot decode image: ") + stbi_failure_reason());
  ImageRGB img(w, h, 3);
  std::memcpy(img.data.data(), px, img.data.size());
  stbi_image_free(px);
  return img;
}

ImageU16 readPngGray16(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  int w = 0, h = 0, n = 0;
  std::uint16_t* px =
      stbi_load_16_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h, &n, 1);
  if (!px) throw Error(path.string(), std::string("cannot decode image: ") + stbi_failure_reason());
  ImageU16 img(w, h, 1);
  std::memcpy(img.data.data(), px, img.data.size() * sizeof(std::uint16_t));
  stbi_image_free(px);
  return img;
}

}  // namespace emnav::render
