#include "tools/stage_log.h"

#include "assets/core/atomic_file.h"

#include <cstdio>

namespace fs = std::filesystem;

namespace emnav::tools {

void runSubcommand(const std::vector<std::string>& args, void (*add)(CLI::App&)) {
  CLI::App app;
  app.require_subcommand(1);
  add(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
  app.parse(reversed);
}

StageLog::StageLog(fs::path file) : file_(std::move(file)) {
  if (fs::exists(file_)) log_ = readJson(file_);
}

bool StageLog::upToDate(const std::string& stage, const nlohmann::json& args, const fs::path& output) const {
  return log_.contains(stage) && log_[stage] == args && fs::exists(output);
}

void StageLog::record(const std::string& stage, const nlohmann::json& args) {
  log_[stage] = args;
  writeJsonAtomic(file_, log_);
}

void StageLog::forget(const std::string& stage) {
  if (log_.contains(stage)) log_.erase(stage), writeJsonAtomic(file_, log_);
}

std::vector<std::string> toArgs(const nlohmann::json& args) {
  std::vector<std::string> v;
  for (const auto& a : args) v.push_back(a.get<std::string>());
  return v;
}

void runStage(StageLog& stages, const std::string& name, const nlohmann::json& args, const fs::path& dir,
              const fs::path& output, void (*add)(CLI::App&), bool& upstream_changed) {
  if (!upstream_changed && stages.upToDate(name, args, output)) {
    std::printf("reusing %s\n", dir.c_str());
    return;
  }
  stages.forget(name);
  runSubcommand(toArgs(args), add);
  stages.record(name, args);
  upstream_changed = true;
}

}  // namespace emnav::tools
