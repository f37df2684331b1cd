// emnav: one executable, git-style subcommands. Exit codes: assets/core/exit_codes.h (0 done, 1 bad
// input, 2 bad usage, 3 a bug in emnav).
#include "assets/core/exit_codes.h"
#include "tools/commands.h"

#include <spdlog/spdlog.h>

#include <csignal>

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
  emnav::tools::addRelightCommand(app);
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
  int usage = 0;
  const int rc = emnav::runReportingErrors([&] {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      usage = app.exit(e) == 0 ? 0 : emnav::kUsageExitCode;  // --help, --version: 0
    }
  });
  return rc != 0 ? rc : usage;
}
