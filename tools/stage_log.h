// The reuse of work already done by `emnav demo` and `emnav experiment`: a stage made by one of
// emnav's own subcommands, run in this process exactly as the command line would run it, is
// reused when its output exists and the stage log (DIR/stages.json) holds the same arguments.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::tools {

// Runs one of emnav's own subcommands in this process, exactly as the command line would.
void runSubcommand(const std::vector<std::string>& args, void (*add)(CLI::App&));

// A stage is reused when its output exists and it was made with the same arguments.
class StageLog {
 public:
  explicit StageLog(std::filesystem::path file);
  bool upToDate(const std::string& stage, const nlohmann::json& args, const std::filesystem::path& output) const;
  void record(const std::string& stage, const nlohmann::json& args);
  void forget(const std::string& stage);

 private:
  std::filesystem::path file_;
  nlohmann::json log_ = nlohmann::json::object();
};

std::vector<std::string> toArgs(const nlohmann::json& args);

// One stage made by an emnav subcommand: reused when nothing upstream changed and the stage
// log has the same arguments and `output` exists; otherwise run (and recorded once done), which
// makes every later stage stale.
void runStage(StageLog& stages, const std::string& name, const nlohmann::json& args, const std::filesystem::path& dir,
              const std::filesystem::path& output, void (*add)(CLI::App&), bool& upstream_changed);

}  // namespace emnav::tools
