// Starting the processes of a multi-process job on this machine (`emnav launch`, `emnav bench
// train --processes`): emnav itself with the job's environment variables.
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace emnav::tools {

// A port nothing listens on now (the kernel's pick); rank 0's store binds it a moment later.
int freePort();
// Forks and runs emnav (/proc/self/exe) with argv (argv[0] is its name) and `env` added.
pid_t startEmnav(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env);
// PyTorch's job variables for `rank` of `world` at 127.0.0.1:port (or master_addr).
std::map<std::string, std::string> jobVariables(int rank, int local_rank, int world, int port,
                                                const std::string& master_addr = "127.0.0.1");
// An exit status as the shell shows it: the code, or 128 + the signal.
int exitStatusOf(int wait_status);

}  // namespace emnav::tools
