#include "render/backend_choice.h"

namespace emnav::render {

std::string resolveBackend(const std::string& backend, int width, int height) {
  if (backend != "auto") return backend;
  return long(width) * long(height) >= kOsmesaFromPixels ? "osmesa" : "embree";
}

std::string autoBackendHelp() {
  if (kOsmesaFromPixels == std::numeric_limits<long>::max())
    return "auto = embree (faster than osmesa at every size `emnav bench render` measured, 64x48 to 640x480)";
  return "auto = embree below " + std::to_string(kOsmesaFromPixels) + " pixels per view, osmesa from there " +
         "(the faster one in `emnav bench render`)";
}

}  // namespace emnav::render
