// PNG files for rendered and drawn images (libpng writes, stb_image reads). Every write is
// atomic: the file appears complete or not at all. Errors throw emnav::Error naming the file.
//
// Encodings (readable by any PNG tool):
//   RGB       8-bit RGB.
//   depth     16-bit grey, MatterSim's convention: value = round(depth_m * 4000) (0.25 mm
//             units), clamped to 65535 (16.38 m); 0 = no depth.
//   semantic  8-bit RGB colour-coded ids (idColor: stable per id, 0 black), for looking at;
//   ids       16-bit grey raw ids (0..65535), for reading back.
#pragma once

#include "render/image.h"

#include <filesystem>
#include <string>

namespace emnav::render {

constexpr float kDepthUnitsPerMetre = 4000.0f;  // MatterSim: depth PNG value / 4000 = metres

// Depth in metres <-> 16-bit MatterSim units (non-finite or <= 0 -> 0).
ImageU16 encodeDepth(const ImageF& depth_m);
ImageF decodeDepth(const ImageU16& depth_units);

// In-memory PNG encoders (compression favours speed: many views are written per panorama).
std::string encodePngRGB(const ImageRGB& img);
std::string encodePngGray16(const ImageU16& img);

void writePngRGB(const std::filesystem::path& path, const ImageRGB& img);
void writePngGray16(const std::filesystem::path& path, const ImageU16& img);
void writeDepthPng(const std::filesystem::path& path, const ImageF& depth_m);
// Colour-coded ids (0 black) and raw ids as 16-bit grey; ids outside 0..65535 throw (store
// region images as region + 1 so that -1 "no region" becomes 0).
ImageRGB colorizeIds(const ImageI& ids);
void writeSemanticPng(const std::filesystem::path& path, const ImageI& ids);
void writeIdPng16(const std::filesystem::path& path, const ImageI& ids);

// Readers: 8-bit RGB (grey and alpha converted) and 16-bit grey (8-bit files widened).
ImageRGB readPngRGB(const std::filesystem::path& path);
ImageU16 readPngGray16(const std::filesystem::path& path);

}  // namespace emnav::render
