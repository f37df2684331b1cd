#include "assets/core/exit_codes.h"

#include "assets/core/atomic_file.h"
#include "assets/core/error.h"

#include <exception>
#include <filesystem>
#include <string>

namespace emnav {

int runReportingErrors(const std::function<void()>& body, std::FILE* err) {
  try {
    body();
    return 0;
  } catch (const Error& e) {
    std::fprintf(err, "emnav: error: %s\n", e.what());
    return kBadInputExitCode;
  } catch (const std::filesystem::filesystem_error& e) {
    // "filesystem error: cannot create directories: Read-only file system [/x/y]" as
    // "/x/y: cannot create directories: Read-only file system", the path first like every error.
    std::string what = e.what();
    if (what.rfind("filesystem error: ", 0) == 0) what = what.substr(18);
    if (const auto cut = what.find(" ["); cut != std::string::npos) what.resize(cut);
    std::fprintf(err, "emnav: error: %s: %s\n", finalPath(e.path1()).c_str(), what.c_str());
    return kBadInputExitCode;
  } catch (const std::exception& e) {
    std::fprintf(err, "emnav: internal error: %s (a bug in emnav; please report it)\n", e.what());
    return kCheckExitCode;
  } catch (...) {
    std::fprintf(err, "emnav: internal error: an exception of unknown type (a bug in emnav; please report it)\n");
    return kCheckExitCode;
  }
}

}  // namespace emnav
