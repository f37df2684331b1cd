// PNG writers round-trip: RGB exactly, depth within 0.25 mm, ids exactly.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "render/color.h"
#include "render/image_io.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <random>

using namespace emnav::render;
namespace fs = std::filesystem;

namespace {
fs::path tmpDir() {
  const fs::path d = fs::temp_directory_path() / ("emnav_test_image_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(ImageIo, RgbRoundTrips) {
  ImageRGB img(37, 21, 3);
  std::mt19937 rng(1);
  for (auto& v : img.data) v = std::uint8_t(rng() & 0xFF);
  const fs::path p = tmpDir() / "rgb.png";
  writePngRGB(p, img);
  const ImageRGB back = readPngRGB(p);
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 21);
  EXPECT_EQ(back.data, img.data);
  // Nothing but the target is left in the folder (atomic write).
  int files = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    files += e.path().filename().string().find(".tmp") == std::string::npos ? 0 : 1;
  EXPECT_EQ(files, 0);
}

TEST(ImageIo, DepthRoundTripsWithinQuarterMillimetre) {
  ImageF d(64, 48, 1, 0.0f);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.01f, 16.0f);
  for (auto& v : d.data) v = u(rng);
  d.at(0, 0) = 0.0f;                                    // no depth
  d.at(1, 0) = std::numeric_limits<float>::infinity();  // no hit -> 0
  d.at(2, 0) = 40.0f;                                   // beyond 16.38 m -> clamped
  d.at(3, 0) = 1.0f;                                    // exactly 4000 units
  const fs::path p = tmpDir() / "depth.png";
  writeDepthPng(p, d);
  const ImageU16 raw = readPngGray16(p);
  EXPECT_EQ(raw.at(0, 0), 0);
  EXPECT_EQ(raw.at(1, 0), 0);
  EXPECT_EQ(raw.at(2, 0), 65535);
  EXPECT_EQ(raw.at(3, 0), 4000);
  const ImageF back = decodeDepth(raw);
  for (std::size_t i = 4; i < d.data.size(); ++i) EXPECT_NEAR(back.data[i], d.data[i], 0.000125f + 1e-6f) << i;
}

TEST(ImageIo, IdsRoundTripAndColoursAreStable) {
  ImageI ids(10, 10, 1, 0);
  for (int i = 0; i < 100; ++i) ids.data[std::size_t(i)] = i * 655;
  const fs::path p = tmpDir() / "ids.png";
  writeIdPng16(p, ids);
  const ImageU16 back = readPngGray16(p);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(int(back.data[std::size_t(i)]), i * 655);

  const fs::path q = tmpDir() / "sem.png";
  writeSemanticPng(q, ids);
  const ImageRGB col = readPngRGB(q);
  EXPECT_EQ(col.at(0, 0, 0) + col.at(0, 0, 1) + col.at(0, 0, 2), 0);  // id 0 is black
  for (int i = 1; i < 100; ++i) {
    const Rgb c = idColor(i * 655);
    const std::uint8_t* px = col.pixel(i % 10, i / 10);
    EXPECT_EQ(px[0], c.r);
    EXPECT_EQ(px[1], c.g);
    EXPECT_EQ(px[2], c.b);
    EXPECT_NE(c, colors::kBlack);
  }
  // Neighbouring ids get clearly different colours.
  for (int i = 1; i < 50; ++i) {
    const Rgb a = idColor(i), b = idColor(i + 1);
    EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 40) << i;
  }
  ids.at(3, 3) = -1;
  EXPECT_THROW(writeIdPng16(tmpDir() / "bad.png", ids), emnav::Error);
  EXPECT_FALSE(fs::exists(tmpDir() / "bad.png"));
}

TEST(ImageIo, ReadingAMissingOrCorruptFileNamesIt) {
  try {
    readPngRGB(tmpDir() / "missing.png");
    FAIL();
  } catch (const emnav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos);
  }
  emnav::writeFileAtomic(tmpDir() / "corrupt.png", "not a png");
  EXPECT_THROW(readPngGray16(tmpDir() / "corrupt.png"), emnav::Error);
}
