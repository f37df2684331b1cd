// Where a process stands in a multi-process training job (issue #20), read from the
// environment variables PyTorch's launchers set, so that jobs are started as PyTorch users
// already start them (torchrun, a cluster scheduler, or `emnav launch`):
//   MASTER_ADDR  host of rank 0, which runs the rendezvous store (default 127.0.0.1)
//   MASTER_PORT  its TCP port (default 29500)
//   RANK         this process, 0 .. WORLD_SIZE-1
//   WORLD_SIZE   the number of processes
//   GLOO_SOCKET_IFNAME  optional: the network interface Gloo binds to (PyTorch's variable)
// Torch-free (emnav_agent_formats): `emnav train` reads it before anything is built.
#pragma once

#include <string>

namespace emnav::agent {

struct JobEnvironment {
  std::string master_addr = "127.0.0.1";
  int master_port = 29500;
  int rank = 0;
  int world_size = 1;
  std::string interface;  // GLOO_SOCKET_IFNAME; empty: the host's default address

  // Throws emnav::Error naming the variable that is missing or wrong (RANK and WORLD_SIZE
  // must be set; RANK < WORLD_SIZE; ports 1..65535).
  static JobEnvironment fromEnvironment();
};

}  // namespace emnav::agent
