// The learner's imitation terms: behaviour cloning on sampled trajectories scores the
// demonstrated action at each state the policy reached, not the action it took. And the
// data-parallel workers' step: the gradient of the mean of the shard losses, clipped, stepped.
#include "agent/train/actor.h"
#include "agent/train/learner.h"
#include "agent/train/replicas.h"
#include "agent/train/synthetic_world.h"
#include "agent/train/worker_threads.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav::agent;

namespace {

struct Fixture {
  std::shared_ptr<const SyntheticWorld> world;
  ModelConfig mc;
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Environment*> ptrs;

  Fixture() {
    SyntheticWorldConfig wc;
    wc.episodes_per_house = 4;
    world = SyntheticWorld::create(wc);
    mc.vocab_size = world->vocabulary().size();
    mc.feature_dim = wc.feature_dim;
    mc.embedding_dim = 16, mc.encoder_hidden = 16, mc.decoder_hidden = 24, mc.attention_dim = 16;
    mc.num_houses = wc.houses;
    for (int i = 0; i < 8; ++i) envs.push_back(world->makeEnvironment()), ptrs.push_back(envs.back().get());
  }
  std::vector<Trajectory> run(ActMode mode) {
    torch::manual_seed(4);
    Actor actor(mc, 1);
    return actor.run(ptrs, world->episodes(), std::vector<ActMode>(ptrs.size(), mode), 10);
  }
  double loss(const std::vector<Trajectory>& batch, double bc, double sampled_bc) {
    LearnerConfig lc;
    lc.bc_weight = bc, lc.sampled_bc_weight = sampled_bc, lc.rl_weight = 0, lc.env_weight = 0;
    torch::manual_seed(21);
    Learner learner(RcmModel(mc), lc);
    return learner.loss(batch).item<double>();
  }
};

}  // namespace

TEST(AgentLearner, SampledBehaviourCloningScoresTheDemonstratedAction) {
  Fixture f;
  const auto teacher = f.run(ActMode::kTeacher);
  // The same trajectories labelled as sampled: taken action == demonstrated action, so the
  // sampled-BC term must equal the teacher-forced BC term of the same states.
  auto relabelled = teacher;
  for (auto& t : relabelled) t.mode = ActMode::kSample;
  const double bc = f.loss(teacher, 1, 0);
  EXPECT_GT(bc, 0.1);
  EXPECT_NEAR(f.loss(relabelled, 0, 1), bc, 1e-5);
  EXPECT_NEAR(f.loss(relabelled, 1, 0), 0.0, 1e-9);  // no teacher-forced trajectory left
  EXPECT_NEAR(f.loss(teacher, 0, 1), 0.0, 1e-9);     // no sampled trajectory

  // Genuinely sampled trajectories: where the policy left the demonstration the target is the
  // demonstrated action, so the term changes when the demonstrations are replaced by the
  // actions taken (which is what scoring the taken action would compute).
  const auto sampled = f.run(ActMode::kSample);
  int off = 0;
  for (const auto& t : sampled)
    for (const auto& s : t.steps) off += s.action != s.observation.teacher_action;
  ASSERT_GT(off, 0) << "the untrained policy never left the demonstration";
  auto demo_as_taken = sampled;
  for (auto& t : demo_as_taken)
    for (auto& s : t.steps) s.observation.teacher_action = s.action;
  EXPECT_GT(std::abs(f.loss(demo_as_taken, 0, 1) - f.loss(sampled, 0, 1)), 1e-3);
}

// V-trace in the learner: with the actors' policy equal to the learner's (one process) the
// loss is the Monte Carlo one; with a stale actor (another policy) the importance weights are
// not 1 and the loss differs.
TEST(AgentLearner, VTraceEqualsMonteCarloOnPolicyAndCorrectsAStaleActor) {
  Fixture f;
  const auto sampled = f.run(ActMode::kSample);  // the actor's model: torch::manual_seed(4)
  auto rl_loss = [&](bool vtrace, int seed) {
    LearnerConfig lc;
    lc.bc_weight = 0, lc.sampled_bc_weight = 0, lc.env_weight = 0, lc.rl_weight = 1, lc.vtrace = vtrace;
    torch::manual_seed(seed);
    Learner learner(RcmModel(f.mc), lc);
    LearnStats st;
    const double total = learner.loss(sampled, &st).item<double>();
    return std::make_pair(total, st.pg_loss);
  };
  const auto mc = rl_loss(false, 4), vt = rl_loss(true, 4);  // the learner is the actor
  EXPECT_NE(mc.second, 0.0);
  EXPECT_NEAR(vt.first, mc.first, 1e-5 * std::max(1.0, std::abs(mc.first)));
  EXPECT_NEAR(vt.second, mc.second, 1e-5 * std::max(1.0, std::abs(mc.second)));
  const auto stale_mc = rl_loss(false, 21), stale_vt = rl_loss(true, 21);  // a learner ahead of its actor
  EXPECT_TRUE(std::isfinite(stale_vt.first));
  EXPECT_GT(std::abs(stale_vt.first - stale_mc.first), 1e-4);
}

TEST(AgentLearner, ReplicasStepTheMeanShardLossGradient) {
  Fixture f;
  const auto teacher = f.run(ActMode::kTeacher), sampled = f.run(ActMode::kSample);
  // Two shards, each half teacher-forced and half sampled, as the trainer splits a batch.
  std::vector<Trajectory> a(teacher.begin(), teacher.begin() + 4), b(teacher.begin() + 4, teacher.end());
  a.insert(a.end(), sampled.begin(), sampled.begin() + 4);
  b.insert(b.end(), sampled.begin() + 4, sampled.end());
  LearnerConfig lc;        // every term: BC, REINFORCE, value, environment classifier
  lc.max_grad_norm = 0.5;  // small enough to clip: the norm is of the averaged gradient
  torch::manual_seed(21);
  Learner master(RcmModel(f.mc), lc);
  auto other = [&] {
    torch::manual_seed(99);  // other initial values, replaced: the sharing must be complete
    return std::make_unique<Learner>(RcmModel(f.mc), lc);
  };
  auto replica = other(), untouched = other(), reference = other();
  shareParameters(master.model(), replica->model());
  shareParameters(master.model(), untouched->model());
  {
    torch::NoGradGuard no_grad;  // the reference is a copy, stepped on its own
    auto src = master.model()->named_parameters();
    for (auto& p : reference->model()->named_parameters()) p.value().copy_(src[p.key()]);
  }
  std::vector<torch::Tensor> before;
  for (const auto& p : master.model()->parameters()) before.push_back(p.detach().clone());

  master.backward(a);
  replica->backward(b);
  std::vector<torch::Tensor> shard_a;
  for (const auto& p : master.model()->parameters()) shard_a.push_back(p.grad().clone());
  reference->optimizer().zero_grad();
  ((reference->loss(a) + reference->loss(b)) / 2).backward();
  WorkerThreads threads(2, 1);
  master.step({replica.get()}, &threads);
  reference->step();

  const auto got = master.model()->parameters(), want = reference->model()->parameters();
  const auto shared = replica->model()->parameters();
  double max_diff = 0, max_grad = 0, moved = 0, stepped = 0, param_diff = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(want[i].grad().defined());
    max_diff = std::max(max_diff, (got[i].grad() - want[i].grad()).abs().max().item<double>());
    max_grad = std::max(max_grad, want[i].grad().abs().max().item<double>());
    moved = std::max(moved, (got[i].grad() - shard_a[i]).abs().max().item<double>());
    stepped = std::max(stepped, (got[i] - before[i]).abs().max().item<double>());
    param_diff = std::max(param_diff, (got[i] - want[i]).abs().max().item<double>());
    EXPECT_EQ(shared[i].data_ptr(), got[i].data_ptr());  // the replica reads the stepped values
  }
  double norm = 0;
  for (const auto& p : want) norm += p.grad().pow(2).sum().item<double>();
  EXPECT_NEAR(std::sqrt(norm), 0.5, 1e-4);  // clipped
  EXPECT_GT(max_grad, 1e-3);
  EXPECT_LE(max_diff, 1e-5 * max_grad);
  EXPECT_GT(moved, 1e-4 * max_grad);      // the other shard did change the gradient
  EXPECT_GT(stepped, 1e-4);               // Adam moved the parameters (lr 1e-3)...
  EXPECT_LE(param_diff, 1e-2 * stepped);  // ...as the single learner on the whole batch did

  // A replica that computed nothing counts as a zero gradient: the mean halves.
  master.backward(a);
  for (std::size_t i = 0; i < got.size(); ++i) shard_a[i] = got[i].grad().clone();
  master.step({untouched.get()});
  double half = 0, unclipped = 0;
  for (std::size_t i = 0; i < got.size(); ++i) unclipped += (shard_a[i] / 2).pow(2).sum().item<double>();
  const double scale = std::min(1.0, 0.5 / (std::sqrt(unclipped) + 1e-6));
  for (std::size_t i = 0; i < got.size(); ++i)
    half = std::max(half, (got[i].grad() - shard_a[i] / 2 * scale).abs().max().item<double>());
  EXPECT_LE(half, 1e-5 * max_grad);
}
