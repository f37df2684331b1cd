// The semantics sidecar `<mesh>.semantics.json` (assets/semantics.h), applied to a small mesh
// (two boxes, 24 triangles, written once) as loadScene applies it.
#include "assets/importer.h"
#include "assets/semantics.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Two unit boxes, `floor` and `bed_0`, as ASCII PLY.
std::string twoBoxes() {
  std::string v, f;
  int nv = 0, nf = 0;
  for (int box = 0; box < 2; ++box) {
    const float x0 = 2.0f * float(box);
    for (int i = 0; i < 8; ++i)
      v += std::to_string(x0 + float(i & 1)) + " " + std::to_string(float((i >> 1) & 1)) + " " +
           std::to_string(float((i >> 2) & 1)) + "\n";
    static const int kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : kFaces)
      f += "3 " + std::to_string(8 * box + t[0]) + " " + std::to_string(8 * box + t[1]) + " " +
           std::to_string(8 * box + t[2]) + "\n";
    nv += 8, nf += 12;
  }
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(nv) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(nf) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + v + f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto mesh = emnav::fuzz::writeInput("boxes.ply", twoBoxes());
  emnav::fuzz::writeInput(emnav::assets::sidecarPath(mesh).filename().string(),
                          {reinterpret_cast<const char*>(data), size});
  emnav::fuzz::expectReadOrError([&] {
    emnav::assets::ImportOptions opt;
    opt.log_warnings = false;
    std::vector<std::string> warnings;
    emnav::assets::loadScene(mesh, opt, &warnings);
  });
  return 0;
}
