// emnav: one executable, git-style subcommands. Exit codes: 0 ok, 1 bad input, 2 bad usage.
#include "assets/core/error.h"
#include "tools/commands.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  CLI::App app{"emnav: a headless 3D indoor navigation simulator with a language-following agent"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "emnav 0.1");
  spdlog::set_pattern("%^%l%$: %v");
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emnav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
