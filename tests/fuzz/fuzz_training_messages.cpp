// The asynchronous actor-learner's messages (agent/formats/training_messages.h): the first byte picks
// trajectories or parameters, the rest is the message. Each is decoded twice: with its
// checksum (what the learner and actors do) and without (so that the fuzzer, which cannot
// forge CRCs, reaches the structure's checks). `-emnav_write_seeds=DIR` writes one valid
// message of each kind (tools/fuzz.sh makes the seeds so).
#include "agent/formats/training_messages.h"
#include "tests/fuzz/fuzz_input.h"

#include <cstring>
#include <fstream>

using namespace emnav::agent;

namespace {

void writeSeeds(const std::string& dir) {
  TrajectoryMessage t;
  t.actor = 1, t.policy_version = 3, t.sequence = 2, t.pool_fingerprint = poolFingerprint({"ep_0", "ep_1"});
  t.records.push_back({0, "ep_0", true, true, {2, 1, 0}, {-0.5f, -1.0f, -0.25f}, {1.0f, 0.5f, 3.0f}});
  t.records.push_back({1, "ep_1", false, false, {1, 1}, {-0.1f, -0.2f}, {0.0f, 0.0f}});
  ParameterMessage p;
  p.policy_version = 3;
  p.tensors.push_back({"w", {2, 2}, {1, 2, 3, 4}});
  p.tensors.push_back({"b", {2}, {0.5f, -0.5f}});
  std::ofstream(dir + "/trajectories.bin", std::ios::binary) << char(1) << encodeTrajectories(t);
  std::ofstream(dir + "/parameters.bin", std::ios::binary) << char(0) << encodeParameters(p);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const char* flag = "-emnav_write_seeds=";
  for (int i = 1; i < *argc; ++i)
    if (std::strncmp((*argv)[i], flag, std::strlen(flag)) == 0) {
      writeSeeds((*argv)[i] + std::strlen(flag));
      std::exit(0);
    }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool trajectories = data[0] & 1;
  for (const bool verify : {true, false})
    emnav::fuzz::expectReadOrError([&] {
      if (trajectories) {
        const TrajectoryMessage m = decodeTrajectories(bytes, emnav::fuzz::scratch().string(), verify);
        volatile std::size_t steps = 0;
        for (const auto& r : m.records) steps = steps + r.actions.size() + r.rewards.size() + r.episode_id.size();
      } else {
        const ParameterMessage m = decodeParameters(bytes, emnav::fuzz::scratch().string(), verify);
        volatile float sum = 0;
        for (const auto& t : m.tensors)
          if (!t.values.empty()) sum = sum + t.values.front() + t.values.back();
      }
    });
  return 0;
}
