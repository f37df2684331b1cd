// Meshes through assimp (assets/importer.h). The first byte picks the file's extension, which
// picks assimp's importer; the rest is the file.
#include "assets/importer.h"
#include "tests/fuzz/fuzz_input.h"

#include <array>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr std::array<const char*, 8> kExtensions = {"obj", "ply", "glb", "gltf", "stl", "off", "ifc", "dae"};
  if (size == 0) return 0;
  const std::string name = std::string("mesh.") + kExtensions[data[0] % kExtensions.size()];
  const auto path = emnav::fuzz::writeInput(name, {reinterpret_cast<const char*>(data + 1), size - 1});
  emnav::fuzz::expectReadOrError([&] {
    emnav::assets::ImportOptions opt;
    opt.load_sidecar = false, opt.log_warnings = false;
    opt.assimp_timeout_s = 5;  // under libFuzzer's -timeout, so that a hang is emnav's error
    std::vector<std::string> warnings;
    emnav::assets::loadScene(path, opt, &warnings);
  });
  return 0;
}
