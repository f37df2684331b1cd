// The container of a checkpoint (checkpoint.h) or a vision model (vision_net.h), sealed when
// written and checked by emnav before LibTorch reads it. Both are a torch::serialize archive: a
// zip whose entries all lie in one folder (P/data.pkl, P/version, P/constants.pkl, P/code/...,
// P/data/N). LibTorch's reader (miniz, its unpickler, the TorchScript compiler) is not
// instrumented in the fuzz build, so the fuzzer cannot search it, and it throws exceptions that
// are no c10::Error on some damaged files (std::invalid_argument from std::stoull on a bad
// `version`, torch::jit::ErrorReport on a damaged entry name). So:
// - the seal: emnav sets the zip's comment to "emnav crc32 XXXXXXXX", the CRC-32 (zlib) of every
//   byte before it; a file damaged anywhere else (a flipped byte, cut short) fails the check;
// - the check: the seal, when the file has one (files written before 2026-12-18 have none),
//   then the structure read with minizip (assets/zip_archive.h): the directory parses, the
//   records LibTorch needs are there, `version` is a number, and, in a file without a seal,
//   every entry's CRC matches.
// Torch-free (emnav_agent_formats).
#pragma once

#include <filesystem>
#include <string>

namespace emnav::agent {

// `zip` (as torch::serialize::OutputArchive::save_to writes it: no comment) with the seal;
// throws emnav::Error when `zip` does not end with an empty zip comment.
std::string sealTorchArchive(std::string zip);

// Throws emnav::Error(path, "not an emnav <what>: ...") naming what is wrong (what: "checkpoint",
// "vision model").
void checkTorchArchive(const std::filesystem::path& path, const std::string& what);

}  // namespace emnav::agent
