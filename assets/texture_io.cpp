#include "assets/texture_io.h"

#include <stb/stb_image.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace emnav::assets {

bool decodeTexture(const void* bytes, std::size_t size, const std::string& source, Texture& out, std::string* why) {
  int w = 0, h = 0, n = 0;
  const auto* b = static_cast<const stbi_uc*>(bytes);
  if (!stbi_info_from_memory(b, int(size), &w, &h, &n)) {
    if (why) *why = stbi_failure_reason() ? stbi_failure_reason() : "unknown image format";
    return false;
  }
  const int want = (n == 2 || n == 4) ? 4 : 3;  // keep alpha when there is one
  stbi_uc* px = stbi_load_from_memory(b, int(size), &w, &h, &n, want);
  if (!px) {
    if (why) *why = stbi_failure_reason() ? stbi_failure_reason() : "cannot decode";
    return false;
  }
  out.source = source;
  out.width = w;
  out.height = h;
  out.channels = want;
  out.texels.assign(px, px + std::size_t(w) * h * want);
  stbi_image_free(px);
  return true;
}

bool loadTextureFile(const std::filesystem::path& path, Texture& out, std::string* why) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    if (why) *why = "no such file or not readable";
    return false;
  }
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.empty()) {
    if (why) *why = "empty file";
    return false;
  }
  return decodeTexture(bytes.data(), bytes.size(), path.string(), out, why);
}

}  // namespace emnav::assets
