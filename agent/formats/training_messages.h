// The two messages of the asynchronous actor-learner (issue #20, `emnav train --distributed
// async`), as bytes: actors send finished trajectories to the learner, the learner publishes
// its parameters to the actors. Torch-free (emnav_agent_formats), so that the fuzz build reads
// them. Both are little-endian, versioned, and end in the CRC-32 (zlib) of every byte before
// it; the decoders check every length against the bytes left before allocating, and throw
// emnav::Error naming `source` (e.g. "trajectory message from actor 2") for anything else.
//
// A trajectory carries no observations: the learner has the same houses, features and
// episode pool, and replays the actions in its own environment (an episode's observations
// follow from its actions), which keeps a message to a few hundred bytes an episode.
//   "EMTJ" u32 version=1 | u32 actor | i64 policy_version | i64 sequence | u64 pool_fingerprint
//   | f32 act_seconds | f32 wait_seconds | u32 records | per record: u64 pool_index, u32 id_length, id bytes, u8 mode
//   (0 teacher, 1 sample), u8 stopped, u32 steps, steps x (i32 action, f32 behaviour_logp, f32 reward) | u32 crc32
//   "EMPM" u32 version=1 | i64 policy_version | u32 tensors | per tensor: u32 name_length,
//   name bytes, u32 rank, rank x i64 dims, prod(dims) x f32 | u32 crc32
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace emnav::agent {

struct TrajectoryRecord {
  std::uint64_t pool_index = 0;  // into the training pool every process builds alike
  std::string episode_id;        // pool[pool_index].id, checked by the learner
  bool sampled = false;          // false: teacher-forced (behaviour cloning)
  bool stopped = false;
  std::vector<int> actions;
  std::vector<float> behaviour_logp, rewards;  // one per action
};

struct TrajectoryMessage {
  std::uint32_t actor = 0;             // the actor's rank
  std::int64_t policy_version = 0;     // the learner update whose parameters acted
  std::int64_t sequence = 0;           // the actor's message count before this one
  std::uint64_t pool_fingerprint = 0;  // poolFingerprint() of the actor's pool
  float act_seconds = 0;               // the actor's time running these episodes
  float wait_seconds = 0;              // and waiting for parameters before them
  std::vector<TrajectoryRecord> records;
};

struct NamedTensor {
  std::string name;
  std::vector<std::int64_t> shape;
  std::vector<float> values;  // prod(shape)
};

struct ParameterMessage {
  std::int64_t policy_version = 0;  // updates the learner had made
  std::vector<NamedTensor> tensors;
};

std::string encodeTrajectories(const TrajectoryMessage& m);
// verify_checksum = false skips the CRC (the fuzz target reaches the structure's checks that way).
TrajectoryMessage decodeTrajectories(std::string_view bytes, const std::string& source, bool verify_checksum = true);

std::string encodeParameters(const ParameterMessage& m);
ParameterMessage decodeParameters(std::string_view bytes, const std::string& source, bool verify_checksum = true);

// FNV-1a of the pool's episode ids in order: actors and learner must train on the same pool.
std::uint64_t poolFingerprint(const std::vector<std::string>& episode_ids);

}  // namespace emnav::agent
