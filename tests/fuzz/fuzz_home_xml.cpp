// A bare Sweet Home 3D Home.xml, parsed and built into a scene (assets/sweethome_scene.h). Its
// models would come from the catalog jar; the catalog here is missing, so every piece becomes
// its box, which keeps an execution to the home's own geometry (walls, rooms, levels, pieces).
#include "assets/sweethome_scene.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("Home.xml", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] {
    std::vector<std::string> warnings;
    emnav::assets::loadSweetHome(path, emnav::fuzz::scratch() / "no-catalog.jar", &warnings);
  });
  return 0;
}
