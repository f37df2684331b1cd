// The asynchronous actor-learner's messages (agent/formats/training_messages.h): what is encoded
// decodes to the same values, and a damaged, cut or lying message is one emnav::Error naming
// its source, never a crash or a huge allocation. The replay (agent/formats/trajectory_replay.h) turns
// a record back into the trajectory the actor ran, on a small environment made here, and
// refuses a record of another episode or other rewards.
#include "agent/formats/training_messages.h"
#include "agent/formats/trajectory_replay.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <memory>

using namespace emnav::agent;

namespace {

TrajectoryMessage sampleTrajectories() {
  TrajectoryMessage m;
  m.actor = 2, m.policy_version = 17, m.sequence = 5, m.pool_fingerprint = poolFingerprint({"a_0", "b_1"});
  m.act_seconds = 0.25f, m.wait_seconds = 0.125f;
  m.records.push_back({1, "b_1", true, true, {2, 1, 0}, {-0.7f, -1.2f, -0.1f}, {0.5f, -0.25f, 2.0f}});
  m.records.push_back({0, "a_0", false, false, {1}, {-0.3f}, {0.0f}});
  return m;
}

ParameterMessage sampleParameters() {
  ParameterMessage p;
  p.policy_version = 40;
  p.tensors.push_back({"encoder.weight", {2, 3}, {1, 2, 3, 4, 5, 6}});
  p.tensors.push_back({"bias", {3}, {-1, 0.5f, 7}});
  p.tensors.push_back({"scalar", {}, {3.5f}});
  return p;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const emnav::Error& e) {
    return e.what();
  }
  return "";
}

// A 1-d corridor: node 0..4, candidate 0 stops, candidate 1 moves on; reward +1 per move,
// +3 for stopping at node 2.
class Corridor : public Environment {
 public:
  Observation reset(const Episode&) override { return at(node_ = 0); }
  StepResult step(int action) override {
    StepResult r;
    if (action == 0) {
      r.done = true, r.reward = node_ == 2 ? 3.0f : 0.0f;
      return r;
    }
    r.reward = 1.0f;
    r.observation = at(++node_);
    r.done = node_ == 4;
    return r;
  }

 private:
  Observation at(int node) const {
    Observation o;
    o.num_candidates = node < 4 ? 2 : 1;
    o.viewpoint = "n" + std::to_string(node);
    return o;
  }
  int node_ = 0;
};

}  // namespace

TEST(TrainingMessages, TrajectoriesRoundTrip) {
  const TrajectoryMessage m = sampleTrajectories();
  const TrajectoryMessage d = decodeTrajectories(encodeTrajectories(m), "test");
  EXPECT_EQ(d.actor, 2u);
  EXPECT_EQ(d.policy_version, 17);
  EXPECT_EQ(d.sequence, 5);
  EXPECT_EQ(d.pool_fingerprint, m.pool_fingerprint);
  EXPECT_FLOAT_EQ(d.act_seconds, 0.25f);
  EXPECT_FLOAT_EQ(d.wait_seconds, 0.125f);
  ASSERT_EQ(d.records.size(), 2u);
  EXPECT_EQ(d.records[0].episode_id, "b_1");
  EXPECT_TRUE(d.records[0].sampled);
  EXPECT_TRUE(d.records[0].stopped);
  EXPECT_EQ(d.records[0].actions, (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(d.records[0].behaviour_logp, m.records[0].behaviour_logp);
  EXPECT_EQ(d.records[0].rewards, m.records[0].rewards);
  EXPECT_FALSE(d.records[1].sampled);
  EXPECT_EQ(d.records[1].pool_index, 0u);
}

TEST(TrainingMessages, ParametersRoundTrip) {
  const ParameterMessage p = sampleParameters();
  const ParameterMessage d = decodeParameters(encodeParameters(p), "test");
  EXPECT_EQ(d.policy_version, 40);
  ASSERT_EQ(d.tensors.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.tensors[i].name, p.tensors[i].name);
    EXPECT_EQ(d.tensors[i].shape, p.tensors[i].shape);
    EXPECT_EQ(d.tensors[i].values, p.tensors[i].values);
  }
}

TEST(TrainingMessages, EveryCutAndEveryChangedByteIsAnErrorNamingTheSource) {
  for (const std::string& bytes : {encodeTrajectories(sampleTrajectories()), encodeParameters(sampleParameters())}) {
    const bool traj = bytes.compare(0, 4, "EMTJ") == 0;
    auto decode = [&](const std::string& b) {
      if (traj)
        decodeTrajectories(b, "message from actor 3");
      else
        decodeParameters(b, "message from actor 3");
    };
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::string e = errorOf([&] { decode(bytes.substr(0, n)); });
      EXPECT_EQ(e.rfind("message from actor 3: ", 0), 0u) << "cut at " << n << ": " << e;
    }
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      std::string b = bytes;
      b[i] = char(b[i] ^ 0x41);
      const std::string e = errorOf([&] { decode(b); });
      EXPECT_EQ(e.rfind("message from actor 3: ", 0), 0u) << "byte " << i << ": " << e;
    }
  }
  EXPECT_NE(errorOf([] {
              decodeParameters(encodeTrajectories(sampleTrajectories()), "m");
            }).find("not an emnav parameter message"),
            std::string::npos);
}

TEST(TrainingMessages, LyingCountsAndValuesAreRefusedWithoutTheChecksum) {
  // With the checksum skipped (as the fuzz target reads), the structure's own checks hold.
  std::string b = encodeTrajectories(sampleTrajectories());
  const std::size_t records_at = 4 + 4 + 4 + 8 + 8 + 8 + 4 + 4;
  std::uint32_t huge = 0x7fffffff;
  std::memcpy(b.data() + records_at, &huge, 4);
  EXPECT_NE(
      errorOf([&] { decodeTrajectories(b, "m", false); }).find("records 2147483647 is more than the message holds"),
      std::string::npos);

  TrajectoryMessage m = sampleTrajectories();
  m.records[0].behaviour_logp[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorOf([&] { decodeTrajectories(encodeTrajectories(m), "m"); }).find("record 0: step 1"),
            std::string::npos);
  m = sampleTrajectories();
  m.records[0].actions[0] = -4;
  EXPECT_NE(errorOf([&] { decodeTrajectories(encodeTrajectories(m), "m"); }).find("action -4"), std::string::npos);

  ParameterMessage p = sampleParameters();
  p.tensors[0].shape = {1 << 14, 1 << 14};  // claims 1 GB of floats
  EXPECT_NE(errorOf([&] { decodeParameters(encodeParameters(p), "m"); }).find("more than the message holds"),
            std::string::npos);
  p = sampleParameters();
  p.tensors[1].shape = {-3};
  EXPECT_NE(errorOf([&] { decodeParameters(encodeParameters(p), "m"); }).find("dimension -3"), std::string::npos);
}

TEST(TrainingMessages, PoolFingerprintSeparatesIds) {
  EXPECT_NE(poolFingerprint({"ab", "c"}), poolFingerprint({"a", "bc"}));
  EXPECT_NE(poolFingerprint({"a", "b"}), poolFingerprint({"b", "a"}));
  EXPECT_EQ(poolFingerprint({"a", "b"}), poolFingerprint({"a", "b"}));
}

TEST(TrajectoryReplay, ARecordReplaysToTheActorsTrajectory) {
  Corridor env;
  Episode e;
  e.id = "ep_7";
  // The actor's run: move, move, stop at node 2.
  Trajectory t;
  t.episode = e, t.mode = ActMode::kSample, t.stopped = true;
  for (const auto [a, r] : std::initializer_list<std::pair<int, float>>{{1, 1.0f}, {1, 1.0f}, {0, 3.0f}}) {
    TrajectoryStep s;
    s.action = a, s.reward = r, s.behaviour_logp = -0.5f;
    t.steps.push_back(s);
    t.total_reward += r;
  }
  const TrajectoryRecord rec = recordOf(t, 7);
  const Trajectory back = replay(env, e, rec, "actor 1");
  ASSERT_EQ(back.steps.size(), 3u);
  EXPECT_EQ(back.steps[0].observation.viewpoint, "n0");
  EXPECT_EQ(back.steps[2].observation.viewpoint, "n2");
  EXPECT_EQ(back.steps[1].action, 1);
  EXPECT_FLOAT_EQ(back.steps[2].behaviour_logp, -0.5f);
  EXPECT_FLOAT_EQ(back.total_reward, 5.0f);
  EXPECT_TRUE(back.stopped);
  EXPECT_EQ(back.mode, ActMode::kSample);

  Episode other = e;
  other.id = "ep_8";
  EXPECT_NE(errorOf([&] { replay(env, other, rec, "actor 1"); }).find("actor 1: episode 'ep_7' is not the learner's"),
            std::string::npos);
  TrajectoryRecord wrong = rec;
  wrong.rewards[2] = 0.0f;
  EXPECT_NE(errorOf([&] { replay(env, e, wrong, "actor 1"); }).find("step 2 replays with reward 3"), std::string::npos);
  wrong = rec;
  wrong.actions = {1, 0, 1}, wrong.rewards = {1, 0, 1}, wrong.behaviour_logp = {0, 0, 0}, wrong.stopped = false;
  EXPECT_NE(errorOf([&] { replay(env, e, wrong, "actor 1"); }).find("ends at step 1 of 3"), std::string::npos);
  wrong = rec;
  wrong.actions = {1, 1, 1, 1, 1}, wrong.rewards.assign(5, 1.0f), wrong.behaviour_logp.assign(5, 0.0f);
  EXPECT_NE(errorOf([&] { replay(env, e, wrong, "actor 1"); }).find("ends at step 3 of 5"), std::string::npos);
}
