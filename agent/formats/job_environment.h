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

// `emnav train --distributed sync|async`: how the job's processes share the work.
enum class JobMode {
  kSync,   // every process acts and learns; gradients all-reduced (DDP-style)
  kAsync,  // rank 0 learns, the others act (async_training.h)
};

struct AsyncOptions {
  int publish_every = 1;  // the learner publishes its parameters every K updates
  int max_queue = 2;      // an actor waits while this many of its messages wait unread
  // Deterministic: update j learns on every actor's batch j, which acted with the parameters of
  // update j-1 (exactly one update of staleness); publish_every must be 1. For tests of the
  // correction: the learner waits for every actor (up to the job's timeout), so no faults.
  bool lockstep = false;
};

struct DistributedJob {
  JobEnvironment env;
  JobMode mode = JobMode::kSync;
  AsyncOptions async;
  // How long a process waits for a peer (a collective, a message, a learner restarting)
  // before it fails: rank 0's evaluations run while the others wait.
  int timeout_seconds = 3600;
};

}  // namespace emnav::agent
