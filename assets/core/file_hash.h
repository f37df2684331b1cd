// A file's content hash (FNV-1a, 64 bits, as 16 hex digits): what the stages record of their
// inputs, so that a changed input is noticed and the same one reused.
#pragma once

#include <filesystem>
#include <string>

namespace emnav {

// Throws emnav::Error naming the file when it cannot be read.
std::string fileHash(const std::filesystem::path& path);

}  // namespace emnav
