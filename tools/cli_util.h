// Small helpers shared by the subcommands: option parsing and the config.json every run writes.
#pragma once

#include "render/camera.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace emnav::tools {

// "x,y,z" -> vector; throws emnav::Error naming the option.
Eigen::Vector3f parseVec3(const std::string& option, const std::string& text);
// "WxH" -> (w, h); throws emnav::Error naming the option.
std::pair<int, int> parseSize(const std::string& option, const std::string& text);
// "1,2,4" -> {1, 2, 4}: positive integers; throws emnav::Error naming the option.
std::vector<int> parseIntList(const std::string& option, const std::string& text);
// "a,b,,c" -> {"a", "b", "", "c"}: the items between commas ("" has none, nor does a trailing comma).
std::vector<std::string> splitCommas(const std::string& text);
// The same without empty items, for option lists: "vln,,ndh" -> {"vln", "ndh"}.
std::vector<std::string> splitList(const std::string& text);
// {"vln", "ndh"} -> "vln,ndh".
std::string joinList(const std::vector<std::string>& items);
// Writes DIR/config.json (atomically) with the command name and its options.
void writeConfig(const std::filesystem::path& dir, const std::string& command, const nlohmann::json& options);
// Threads to use: 0 -> hardware concurrency.
int resolveThreads(int requested);
// Re-executes this process with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 unless the variable is
// set (LibTorch training is faster with it; see cli_util.cpp), and with OMP_WAIT_POLICY=passive
// unless set when `passive_openmp` (for commands whose CNN runs 2 OpenMP threads). Returns only
// when it did not re-execute.
void reexecForTraining(bool passive_openmp = false);

}  // namespace emnav::tools
