// emnav: one executable, git-style subcommands. Exit codes: 0 ok, 1 bad input, 2 bad usage.
#include "assets/core/atomic_file.h"
#include "assets/core/error.h"
#include "tools/commands.h"

#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"emnav: a headless 3D indoor navigation simulator with a language-following agent"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "emnav 0.1");
  spdlog::set_pattern("%^%l%$: %v");
  // A file-size limit (ulimit -f) makes a write fail, which every writer reports naming its file,
  // instead of killing the process half-way.
  std::signal(SIGXFSZ, SIG_IGN);
  // Subcommands, in the order of the pipeline.
  emnav::tools::addInfoCommand(app);
  emnav::tools::addImportCommand(app);
  emnav::tools::addAuditCommand(app);
  emnav::tools::addRenderCommand(app);
  emnav::tools::addGenHousesCommand(app);
  emnav::tools::addGraphCommand(app);
  emnav::tools::addGenTasksCommand(app);
  emnav::tools::addEvalCommand(app);
#ifdef EMNAV_WITH_AGENT
  emnav::tools::addDemoCommand(app);  // the main job first
  emnav::tools::addFeaturesCommand(app);
  emnav::tools::addTrainCommand(app);
  emnav::tools::addEvaluateCommand(app);
  emnav::tools::addExperimentCommand(app);
#endif
  emnav::tools::addLaunchCommand(app);
  emnav::tools::addRolloutCommand(app);
  emnav::tools::addBenchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const emnav::Error& e) {
    std::fprintf(stderr, "emnav: error: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // "filesystem error: cannot create directories: Read-only file system [/x/y]" as
    // "/x/y: cannot create directories: Read-only file system", the path first like every error.
    std::string what = e.what();
    if (what.rfind("filesystem error: ", 0) == 0) what = what.substr(18);
    if (const auto cut = what.find(" ["); cut != std::string::npos) what.resize(cut);
    std::fprintf(stderr, "emnav: error: %s: %s\n", emnav::finalPath(e.path1()).c_str(), what.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emnav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
