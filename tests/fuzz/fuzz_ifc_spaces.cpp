// The IFC text that assimp does not hand over: IfcSpace names and LongNames (assets/ifc_text.h).
#include "assets/ifc_text.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("fuzz.ifc", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] { emnav::assets::readIfcSpaces(path); });
  return 0;
}
