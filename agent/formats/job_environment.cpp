#include "agent/formats/job_environment.h"

#include "assets/core/error.h"

#include <cerrno>
#include <cstdlib>

namespace emnav::agent {
namespace {

const char* variable(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

long integerVariable(const char* name, long lo, long hi) {
  const char* v = variable(name);
  if (!v) throw Error(std::string("environment variable ") + name, "not set (emnav launch, or torchrun, sets it)");
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v, &end, 10);
  if (errno != 0 || *end != '\0' || x < lo || x > hi)
    throw Error(std::string("environment variable ") + name,
                "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + v + "'");
  return x;
}

}  // namespace

JobEnvironment JobEnvironment::fromEnvironment() {
  JobEnvironment e;
  if (const char* a = variable("MASTER_ADDR")) e.master_addr = a;
  if (variable("MASTER_PORT")) e.master_port = int(integerVariable("MASTER_PORT", 1, 65535));
  e.world_size = int(integerVariable("WORLD_SIZE", 1, 1024));
  e.rank = int(integerVariable("RANK", 0, e.world_size - 1));
  if (const char* i = variable("GLOO_SOCKET_IFNAME")) e.interface = i;
  return e;
}

}  // namespace emnav::agent
