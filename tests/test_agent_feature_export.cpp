// `emnav features --export`: a feature file in the layouts existing VLN code reads, checked by
// reading each back as that code does (Debian's python3): the R2R TSV as MatterSim's
// read_img_features (csv.DictReader with its field names, base64 -> float32 -> reshape(36, -1))
// and the HDF5 file as h5py-based codebases (f[scan + "_" + viewpoint][...]).
#include "agent/formats/feature_export.h"
#include "agent/formats/feature_file.h"
#include "assets/core/atomic_file.h"
#include "tests/support/asset_fixtures.h"
#include "tests/support/cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace emnav;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 5;

// Three viewpoints of two scans, value = 1000 * row + 10 * view + k (exact in float32).
fs::path writeFixture(const fs::path& dir) {
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"house_000", "aa11"}, {"house_000", "bb22"}, {"house_001", "cc33"}};
  std::vector<float> data;
  for (std::size_t r = 0; r < keys.size(); ++r)
    for (int v = 0; v < 36; ++v)
      for (int k = 0; k < kDim; ++k) data.push_back(float(1000 * r + 10 * v + k) + 0.25f);
  const fs::path file = dir / "features.bin";
  agent::writeFeatureFile(file, kDim, keys, data, {{"cnn", {{"width", 64}, {"height", 48}}}, {"vfov_degrees", 60.0}});
  return file;
}

// Runs a Python script with Debian's interpreter; its stdout (JSON), or "" on failure.
std::string python(const fs::path& dir, const std::string& script) {
  testkit::writeText(dir / "read.py", script);
  const std::string cmd = "/usr/bin/python3 '" + (dir / "read.py").string() + "' >'" + (dir / "py.txt").string() +
                          "' 2>'" + (dir / "py_err.txt").string() + "'";
  return std::system(cmd.c_str()) == 0 ? readFile(dir / "py.txt") : "";
}

// Every exported viewpoint against the feature file: D values per view, then zeros to `width`.
void expectSameViews(const nlohmann::json& got, const agent::FeatureFile& f, int width) {
  ASSERT_EQ(got.size(), f.size());
  for (const auto& [scan, viewpoint] : f.index()) {
    const nlohmann::json& views = got.at(scan + "_" + viewpoint);
    ASSERT_EQ(views.size(), 36u);
    const float* want = f.find(scan, viewpoint);
    for (int v = 0; v < 36; ++v) {
      ASSERT_EQ(int(views[v].size()), width);
      for (int k = 0; k < width; ++k)
        EXPECT_EQ(views[v][k].get<float>(), k < kDim ? want[v * kDim + k] : 0.0f) << scan << " " << v << " " << k;
    }
  }
}

}  // namespace

TEST(FeatureExport, MatterSimsReaderReadsTheTsvAsTheFeatureFile) {
  const fs::path dir = testkit::scratchDir("export_tsv");
  const fs::path bin = writeFixture(dir);
  const testkit::RunResult r = testkit::runEmnav("features --export r2r-tsv --features '" + bin.string() + "' --out '" +
                                                 (dir / "ResNet-152-imagenet.tsv").string() + "' --pad-to 8");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("3 viewpoints x 36 views x 8 floats"), std::string::npos) << r.out;
  const std::string out = python(dir, R"(
import base64, csv, json, sys
import numpy as np
csv.field_size_limit(sys.maxsize)
TSV_FIELDNAMES = ['scanId', 'viewpointId', 'image_w', 'image_h', 'vfov', 'features']
features, geometry = {}, set()
with open(')" + (dir / "ResNet-152-imagenet.tsv").string() +
                                          R"(', 'r') as tsv_in_file:
    reader = csv.DictReader(tsv_in_file, delimiter='\t', fieldnames=TSV_FIELDNAMES)
    for item in reader:
        long_id = item['scanId'] + '_' + item['viewpointId']
        features[long_id] = np.frombuffer(base64.b64decode(item['features'].encode('ascii')),
                                          dtype=np.float32).reshape((36, -1)).tolist()
        geometry.add((int(item['image_w']), int(item['image_h']), int(item['vfov'])))
print(json.dumps({'features': features, 'geometry': sorted(geometry)}))
)");
  ASSERT_FALSE(out.empty()) << readFile(dir / "py_err.txt");
  const nlohmann::json got = nlohmann::json::parse(out);
  EXPECT_EQ(got["geometry"], nlohmann::json::parse("[[64, 48, 60]]"));
  expectSameViews(got["features"], *agent::FeatureFile::open(bin), 8);
  fs::remove_all(dir);
}

TEST(FeatureExport, H5pyReadsADatasetPerViewpoint) {
  const fs::path dir = testkit::scratchDir("export_h5");
  const fs::path bin = writeFixture(dir);
  if (std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") != 0)
    GTEST_SKIP() << "Debian's python3-h5py is not installed (tools/install-deps.sh --test installs it)";
  const testkit::RunResult r = testkit::runEmnav("features --export hdf5 --features '" + bin.string() + "' --out '" +
                                                 (dir / "features.h5").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string out = python(dir, R"(
import json
import h5py
with h5py.File(')" + (dir / "features.h5").string() +
                                          R"(', 'r') as f:
    print(json.dumps({'features': {k: f[k][...].tolist() for k in f.keys()},
                      'dim': int(f.attrs['feature_dim']), 'dtype': str(f[list(f.keys())[0]].dtype)}))
)");
  ASSERT_FALSE(out.empty()) << readFile(dir / "py_err.txt");
  const nlohmann::json got = nlohmann::json::parse(out);
  EXPECT_EQ(got["dim"], kDim);
  EXPECT_EQ(got["dtype"], "float32");
  expectSameViews(got["features"], *agent::FeatureFile::open(bin), kDim);
  fs::remove_all(dir);
}

TEST(FeatureExport, Base64IsPythonsB64encode) {
  EXPECT_EQ(agent::base64Encode("", 0), "");
  EXPECT_EQ(agent::base64Encode("f", 1), "Zg==");
  EXPECT_EQ(agent::base64Encode("fo", 2), "Zm8=");
  EXPECT_EQ(agent::base64Encode("foobar", 6), "Zm9vYmFy");
  const unsigned char bytes[] = {0xff, 0xfe, 0x00, 0x80};
  EXPECT_EQ(agent::base64Encode(bytes, 4), "//4AgA==");
}

TEST(FeatureExport, BadInputIsOneLineAndWritesNothing) {
  const fs::path dir = testkit::scratchDir("export_bad");
  const fs::path bin = writeFixture(dir);
  const fs::path out = dir / "out.tsv";
  testkit::RunResult r = testkit::runEmnav("features --export r2r-tsv --features '" + bin.string() + "' --out '" +
                                           out.string() + "' --pad-to 3");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "emnav: error: --pad-to: 3 is narrower than the features' 5 values per view\n");
  EXPECT_FALSE(fs::exists(out));
  testkit::writeText(dir / "broken.bin", "not a feature file");
  r = testkit::runEmnav("features --export hdf5 --features '" + (dir / "broken.bin").string() + "' --out '" +
                        out.string() + "'");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("broken.bin"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(testkit::runEmnav("features --export hdf5 --out '" + out.string() + "'").code, 2);  // no --features
  EXPECT_EQ(testkit::runEmnav("features --export npz --features '" + bin.string() + "' --out x").code, 2);
  fs::remove_all(dir);
}
