#include "assets/core/file_hash.h"

#include "assets/core/atomic_file.h"

#include <cstdint>
#include <cstdio>

namespace emnav {

std::string fileHash(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace emnav
