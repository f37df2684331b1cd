#include "agent/formats/feature_export.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace emnav::agent {

namespace fs = std::filesystem;

FeatureExport parseFeatureExport(const std::string& name) {
  if (name == "r2r-tsv") return FeatureExport::kR2rTsv;
  if (name == "hdf5") return FeatureExport::kHdf5;
  throw Error("--export", "expected r2r-tsv or hdf5, got '" + name + "'");
}

std::vector<std::string> featureExportNames() { return {"r2r-tsv", "hdf5"}; }

std::string base64Encode(const void* data, std::size_t n) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v = unsigned(b[i]) << 16 | (i + 1 < n ? unsigned(b[i + 1]) << 8 : 0u) | (i + 2 < n ? b[i + 2] : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

namespace {

// One viewpoint's [36, width] floats: its D values per view, then zeros.
void paddedViews(const float* views, int dim, int width, std::vector<float>& out) {
  out.assign(std::size_t(36) * std::size_t(width), 0.0f);
  for (int v = 0; v < 36; ++v)
    std::memcpy(out.data() + std::size_t(v) * std::size_t(width), views + std::size_t(v) * std::size_t(dim),
                std::size_t(dim) * sizeof(float));
}

// The view size and field of view the features were rendered at (MatterSim's columns).
struct ViewGeometry {
  int width = 640, height = 480, vfov = 60;
};
ViewGeometry viewGeometry(const FeatureFile& f) {
  ViewGeometry g;
  const nlohmann::json& x = f.extra();
  if (x.contains("cnn") && x["cnn"].is_object()) {
    g.width = x["cnn"].value("width", g.width);
    g.height = x["cnn"].value("height", g.height);
  }
  if (x.contains("vfov_degrees") && x["vfov_degrees"].is_number())
    g.vfov = int(std::lround(x["vfov_degrees"].get<double>()));
  return g;
}

void writeTsv(const FeatureFile& f, const fs::path& tmp, const fs::path& shown, int width) {
  std::ofstream out(tmp, std::ios::binary);
  if (!out) throw Error(shown.string(), "cannot write");
  const ViewGeometry g = viewGeometry(f);
  const std::string geometry =
      "\t" + std::to_string(g.width) + "\t" + std::to_string(g.height) + "\t" + std::to_string(g.vfov) + "\t";
  std::vector<float> row;
  for (const auto& [scan, viewpoint] : f.index()) {
    paddedViews(f.find(scan, viewpoint), f.dim(), width, row);
    // csv.DictWriter's lines: fields joined by tabs, "\r\n" at the end (its lineterminator).
    out << scan << '\t' << viewpoint << geometry << base64Encode(row.data(), row.size() * sizeof(float)) << "\r\n";
  }
  out.flush();
  if (!out) throw Error(shown.string(), "cannot write (disk full?)");
}

// An HDF5 handle closed when it goes out of scope.
struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

void writeHdf5(const FeatureFile& f, const fs::path& tmp, const fs::path& shown, int width) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported here, not printed by the library
  const H5Handle file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw Error(shown.string(), "cannot create the HDF5 file");
  const hsize_t dims[2] = {36, hsize_t(width)};
  const H5Handle space{H5Screate_simple(2, dims, nullptr), H5Sclose};
  std::vector<float> views;
  for (const auto& [scan, viewpoint] : f.index()) {
    paddedViews(f.find(scan, viewpoint), f.dim(), width, views);
    const std::string name = scan + "_" + viewpoint;
    const H5Handle set{
        H5Dcreate2(file.id, name.c_str(), H5T_IEEE_F32LE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    if (set.id < 0 || H5Dwrite(set.id, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, views.data()) < 0)
      throw Error(shown.string(), "cannot write dataset '" + name + "' (disk full?)");
  }
  const H5Handle scalar{H5Screate(H5S_SCALAR), H5Sclose};
  const int dim = f.dim();
  const H5Handle attr{H5Acreate2(file.id, "feature_dim", H5T_STD_I32LE, scalar.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, H5T_NATIVE_INT, &dim) < 0) throw Error(shown.string(), "cannot write");
  if (H5Fflush(file.id, H5F_SCOPE_GLOBAL) < 0) throw Error(shown.string(), "cannot write (disk full?)");
}

}  // namespace

ExportSummary exportFeatures(const FeatureFile& features, FeatureExport format, const fs::path& out, int pad_to) {
  if (pad_to != 0 && pad_to < features.dim())
    throw Error("--pad-to", std::to_string(pad_to) + " is narrower than the features' " +
                                std::to_string(features.dim()) + " values per view");
  const int width = pad_to > 0 ? pad_to : features.dim();
  AtomicPath file(out);
  if (format == FeatureExport::kR2rTsv)
    writeTsv(features, file.tmp(), out, width);
  else
    writeHdf5(features, file.tmp(), out, width);
  file.commit();
  std::error_code ec;
  return {features.size(), width, fs::file_size(out, ec)};
}

}  // namespace emnav::agent
