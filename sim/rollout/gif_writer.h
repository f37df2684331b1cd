// Animated GIFs of rollout steps, written with Debian's giflib. Frames are quantised to a
// fixed 256-colour palette (6x7x6 colour cube + 4 greys), so that every frame shares one
// global colour table and the output is deterministic.
#pragma once

#include "render/image.h"

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::sim {

// The fixed palette index of an 8-bit RGB colour.
int gifPaletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// All frames must have the first frame's size (throws emnav::Error otherwise). delay in
// hundredths of a second; the animation loops forever.
std::string encodeGif(const std::vector<render::ImageRGB>& frames, int delay_cs = 80);
void writeGif(const std::filesystem::path& path, const std::vector<render::ImageRGB>& frames, int delay_cs = 80);

}  // namespace emnav::sim
