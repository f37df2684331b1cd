// Decoding textures with stb_image (PNG, JPEG, BMP, TGA, ...) into assets::Texture.
#pragma once

#include "assets/scene.h"

#include <filesystem>
#include <string>

namespace emnav::assets {

// Decodes an encoded image held in memory; `source` names it in messages. Returns false
// and sets *why when the bytes are not a readable image.
bool decodeTexture(const void* bytes, std::size_t size, const std::string& source, Texture& out, std::string* why);
// Reads and decodes an image file.
bool loadTextureFile(const std::filesystem::path& path, Texture& out, std::string* why);

}  // namespace emnav::assets
