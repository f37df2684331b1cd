// "rgb,depth,semantic" -> render::Output bits: the list `emnav render --outputs` and the Python
// Renderer take.
#pragma once

#include <string>

namespace emnav::render {

// Throws emnav::Error naming `where` for an unknown name or an empty list.
unsigned parseOutputs(const std::string& list, const std::string& where);

}  // namespace emnav::render
