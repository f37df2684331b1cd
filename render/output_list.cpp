#include "render/output_list.h"

#include "assets/core/error.h"
#include "render/renderer.h"

#include <sstream>

namespace emnav::render {

unsigned parseOutputs(const std::string& list, const std::string& where) {
  unsigned out = 0;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "rgb")
      out |= kRGB;
    else if (item == "depth")
      out |= kDepth;
    else if (item == "semantic")
      out |= kSemantic;
    else
      throw Error(where, "unknown output '" + item + "' (expected rgb, depth, semantic)");
  }
  if (!out) throw Error(where, "no outputs asked for");
  return out;
}

}  // namespace emnav::render
