// View features in the layouts other VLN code reads, converted from emnav's feature file
// (feature_file.h) so that a codebase written for Matterport3D runs on emnav's houses:
//   r2r-tsv  MatterSim's precompute_img_features.py: one line per viewpoint, tab-separated,
//            no header: scanId, viewpointId, image_w, image_h, vfov (integer degrees) and the
//            base64 of float32 [36, D] (little-endian, C order). R2R's read_img_features
//            reads it with csv.DictReader(fieldnames=...) -> base64 -> float32 -> reshape(36, -1).
//   hdf5     one dataset per viewpoint named "{scan}_{viewpoint}", float32 [36, D], as
//            later codebases (HAMT, DUET) read h5py files; the file's attributes record the
//            producer and D.
// pad_to > D zero-pads each view's vector to that width (e.g. 2048, the ResNet-152 width a
// baseline's layers expect); 0 keeps D. The file is written under a temporary name and renamed.
#pragma once

#include "agent/formats/feature_file.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace emnav::agent {

enum class FeatureExport : std::uint8_t { kR2rTsv, kHdf5 };
FeatureExport parseFeatureExport(const std::string& name);  // "r2r-tsv" | "hdf5"; throws emnav::Error
std::vector<std::string> featureExportNames();

struct ExportSummary {
  std::size_t viewpoints = 0;
  int dim = 0;  // per view, after padding
  std::uintmax_t bytes = 0;
};

// Throws emnav::Error naming `out` when it cannot be written, or the pad width is below D.
ExportSummary exportFeatures(const FeatureFile& features, FeatureExport format, const std::filesystem::path& out,
                             int pad_to = 0);

// RFC 4648 base64 (with padding) of `n` bytes, as Python's base64.b64encode.
std::string base64Encode(const void* data, std::size_t n);

}  // namespace emnav::agent
