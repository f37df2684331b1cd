// A Sweet Home 3D .sh3d file: a zip (minizip) holding Home.xml and the home's models, read
// through assimp (assets/zip_archive.h, assets/sweethome_scene.h).
#include "assets/sweethome_scene.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = emnav::fuzz::writeInput("home.sh3d", {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] {
    std::vector<std::string> warnings;
    emnav::assets::loadSweetHome(path, emnav::fuzz::scratch() / "no-catalog.jar", &warnings);
  });
  return 0;
}
