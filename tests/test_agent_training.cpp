// Training on the synthetic world: a resumed run ends with exactly the parameters of an
// uninterrupted one; a short run drives the loss down and beats a random policy's success;
// with two data-parallel workers, runs are repeatable and resumable, and rollouts match one
// worker's; an actor process that seeks batch n acts as one that drew the batches before.
#include "agent/train/synthetic_world.h"
#include "agent/train/trainer.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace emnav::agent;
namespace fs = std::filesystem;

namespace {

TrainConfig tinyConfig(const SyntheticWorld& w) {
  TrainConfig c;
  c.model.vocab_size = w.vocabulary().size();
  c.model.feature_dim = w.config().feature_dim;
  c.model.embedding_dim = 32, c.model.encoder_hidden = 32, c.model.decoder_hidden = 64, c.model.attention_dim = 32;
  c.model.num_houses = w.config().houses;
  c.learner.learning_rate = 3e-3;
  c.batch_size = 16;
  c.teacher_fraction = 0.5;
  c.max_steps = 8;
  c.seed = 17;
  c.threads = 1;  // tiny matrices: a second OpenMP thread only adds barriers
  return c;
}

Trainer::EnvFactory factory(std::shared_ptr<const SyntheticWorld> w) {
  return [w] { return w->makeEnvironment(); };
}

double maxDifference(const Trainer& x, const Trainer& y) {
  auto a = x.parameters(), b = y.parameters();
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    for (size_t j = 0; j < a[i].second.size(); ++j) d = std::max(d, double(std::abs(a[i].second[j] - b[i].second[j])));
  return d;
}

double successRate(const SyntheticWorld& w, const std::vector<Trajectory>& ts) {
  int ok = 0;
  for (const auto& t : ts) ok += w.succeeded(t);
  return double(ok) / double(ts.size());
}

}  // namespace

TEST(AgentTraining, ResumedRunMatchesUninterruptedRun) {
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 20;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  cfg.model.dropout = 0.1;  // exercises the torch RNG state too
  cfg.batch_size = 8;
  cfg.learner.lr_decay_iterations = 6;  // and the schedule: a function of the iteration
  cfg.learner.lr_final_fraction = 0.1;
  const fs::path dir = fs::temp_directory_path() / ("emnav_agent_resume_" + std::to_string(::getpid()));
  fs::create_directories(dir);

  Trainer straight(cfg, world->episodes(), factory(world));
  for (int i = 0; i < 6; ++i) straight.iterate();  // 6 x 8 = 48 > 40 episodes: crosses an epoch

  {
    Trainer first(cfg, world->episodes(), factory(world));
    for (int i = 0; i < 3; ++i) first.iterate();
    first.save(dir / "ckpt.pt");
    first.iterate();  // work after the checkpoint is lost, as in a killed run
  }
  ASSERT_TRUE(fs::exists(dir / "ckpt.pt"));
  Trainer resumed(cfg, world->episodes(), factory(world));
  resumed.load(dir / "ckpt.pt");
  EXPECT_EQ(resumed.iteration(), 3);
  for (int i = 0; i < 3; ++i) resumed.iterate();
  EXPECT_EQ(resumed.iteration(), 6);

  auto a = straight.parameters(), b = resumed.parameters();
  ASSERT_EQ(a.size(), b.size());
  double max_diff = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].first, b[i].first);
    ASSERT_EQ(a[i].second.size(), b[i].second.size());
    for (size_t j = 0; j < a[i].second.size(); ++j)
      max_diff = std::max(max_diff, double(std::abs(a[i].second[j] - b[i].second[j])));
  }
  EXPECT_LE(max_diff, 1e-6);
  // And training did move the parameters (the comparison is not vacuous).
  Trainer fresh(cfg, world->episodes(), factory(world));
  auto c = fresh.parameters();
  double moved = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < a[i].second.size(); ++j)
      moved = std::max(moved, double(std::abs(a[i].second[j] - c[i].second[j])));
  EXPECT_GT(moved, 1e-3);
  fs::remove_all(dir);
}

TEST(AgentTraining, LearningRateDecaysLinearlyAndIsApplied) {
  LearnerConfig l;
  l.learning_rate = 2e-3;
  EXPECT_DOUBLE_EQ(l.learningRateAt(1000), 2e-3);  // no schedule: constant
  l.lr_decay_iterations = 10;
  l.lr_final_fraction = 0.1;
  EXPECT_DOUBLE_EQ(l.learningRateAt(0), 2e-3);
  EXPECT_NEAR(l.learningRateAt(5), 2e-3 * 0.55, 1e-15);
  EXPECT_NEAR(l.learningRateAt(10), 2e-4, 1e-15);
  EXPECT_NEAR(l.learningRateAt(25), 2e-4, 1e-15);  // constant after the decay

  // The trainer applies it: the same run with a schedule ends elsewhere.
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 10;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  cfg.batch_size = 8;
  auto decayed = cfg;
  decayed.learner.lr_decay_iterations = 2;
  decayed.learner.lr_final_fraction = 0.01;
  Trainer a(cfg, world->episodes(), factory(world)), b(decayed, world->episodes(), factory(world));
  for (int i = 0; i < 4; ++i) a.iterate(), b.iterate();
  double diff = 0;
  const auto pa = a.parameters(), pb = b.parameters();
  for (size_t i = 0; i < pa.size(); ++i)
    for (size_t j = 0; j < pa[i].second.size(); ++j)
      diff = std::max(diff, double(std::abs(pa[i].second[j] - pb[i].second[j])));
  EXPECT_GT(diff, 1e-5);
}

TEST(AgentTraining, LoadRejectsMissingOrMismatchedCheckpoint) {
  auto world = SyntheticWorld::create({});
  auto cfg = tinyConfig(*world);
  Trainer t(cfg, world->episodes(), factory(world));
  EXPECT_THROW(t.load("/nonexistent/ckpt.pt"), emnav::Error);
  const fs::path p = fs::temp_directory_path() / ("emnav_agent_mismatch_" + std::to_string(::getpid()) + ".pt");
  t.save(p);
  auto other = cfg;
  other.model.decoder_hidden = 48;
  Trainer u(other, world->episodes(), factory(world));
  EXPECT_THROW(u.load(p), emnav::Error);
  fs::remove(p);
}

TEST(AgentTraining, ShortRunLowersLossAndBeatsRandom) {
  SyntheticWorldConfig wc;
  wc.houses = 2;
  wc.grid = 4;
  wc.min_route = 2, wc.max_route = 3;
  wc.episodes_per_house = 32;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  Trainer trainer(cfg, world->episodes(), factory(world));

  const double random_sr = world->randomSuccessRate(cfg.max_steps, 20, 3);
  const double initial_sr = successRate(*world, trainer.rollout(world->episodes(), ActMode::kGreedy));
  double first = 0, last = 0;
  const int iters = 90, window = 10;
  for (int i = 0; i < iters; ++i) {
    auto s = trainer.iterate();
    if (i < window) first += s.bc_loss / window;
    if (i >= iters - window) last += s.bc_loss / window;
  }
  const double trained_sr = successRate(*world, trainer.rollout(world->episodes(), ActMode::kGreedy));
  std::printf("bc loss %.3f -> %.3f; success random %.3f, untrained %.3f, trained %.3f\n", first, last, random_sr,
              initial_sr, trained_sr);
  EXPECT_LT(last, 0.6 * first);
  EXPECT_GT(trained_sr, 3 * random_sr);
  EXPECT_GT(trained_sr, 0.3);
}

TEST(AgentTraining, TwoWorkersAreRepeatableResumableAndRollOutLikeOne) {
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 20;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  cfg.batch_size = 8;
  cfg.workers = 2;
  const fs::path dir = fs::temp_directory_path() / ("emnav_agent_workers_" + std::to_string(::getpid()));
  fs::create_directories(dir);

  // Threads must not make runs depend on timing: two runs agree exactly.
  Trainer straight(cfg, world->episodes(), factory(world)), again(cfg, world->episodes(), factory(world));
  for (int i = 0; i < 6; ++i) straight.iterate(), again.iterate();
  EXPECT_EQ(maxDifference(straight, again), 0.0);
  // Both workers' actor RNGs are checkpointed: a resumed run equals the uninterrupted one.
  {
    Trainer first(cfg, world->episodes(), factory(world));
    for (int i = 0; i < 3; ++i) first.iterate();
    first.save(dir / "ckpt.pt");
  }
  Trainer resumed(cfg, world->episodes(), factory(world));
  resumed.load(dir / "ckpt.pt");
  for (int i = 0; i < 3; ++i) resumed.iterate();
  EXPECT_LE(maxDifference(straight, resumed), 1e-6);
  // Not vacuous: one worker (whole-batch normalisation, one actor RNG) ends elsewhere.
  auto one = cfg;
  one.workers = 1;
  Trainer single(one, world->episodes(), factory(world));
  for (int i = 0; i < 6; ++i) single.iterate();
  EXPECT_GT(maxDifference(straight, single), 1e-5);

  // Rollouts: chunks spread over the workers come back in order, equal to one worker's.
  straight.save(dir / "trained.pt");
  Trainer reader(one, world->episodes(), factory(world));
  reader.loadParameters(dir / "trained.pt");
  const auto eps = world->episodes();
  const auto p = straight.rollout(eps, ActMode::kGreedy), q = reader.rollout(eps, ActMode::kGreedy);
  ASSERT_EQ(p.size(), eps.size());
  ASSERT_EQ(q.size(), eps.size());
  int steps = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].episode.key, eps[i].key);
    ASSERT_EQ(p[i].steps.size(), q[i].steps.size()) << i;
    for (size_t t = 0; t < p[i].steps.size(); ++t, ++steps) EXPECT_EQ(p[i].steps[t].action, q[i].steps[t].action);
  }
  EXPECT_GT(steps, int(eps.size()));
  fs::remove_all(dir);
}

// iterate() encodes each batch's instructions once, with the learner's graph, and the actor
// acts on those values (no dropout: the actor's and the learner's encodings are then the same
// function of the same parameters). The same run with the actor encoding for itself, act()
// then learnOn(), ends with the same parameters and the same losses.
TEST(AgentTraining, SharedEncodingTrainsAsTheActorEncodingItself) {
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 20;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  ASSERT_EQ(cfg.model.dropout, 0.0);
  Trainer shared(cfg, world->episodes(), factory(world)), separate(cfg, world->episodes(), factory(world));
  for (int i = 0; i < 4; ++i) {
    const IterationStats a = shared.iterate();
    const IterationStats b = separate.learnOn(separate.act(), 0.0);
    EXPECT_NEAR(a.loss, b.loss, 1e-5 * (1 + std::abs(b.loss))) << "iteration " << i;
    EXPECT_EQ(a.steps, b.steps) << "iteration " << i;
  }
  EXPECT_LE(maxDifference(shared, separate), 1e-6);
  // Not vacuous: another seed's run ends elsewhere.
  auto other = cfg;
  other.seed += 1;
  Trainer elsewhere(other, world->episodes(), factory(world));
  for (int i = 0; i < 4; ++i) elsewhere.iterate();
  EXPECT_GT(maxDifference(shared, elsewhere), 1e-4);
}

// An actor process (restrictToWorker) that starts at batch n (seekBatch) acts as one that drew
// the n batches before: the same episodes, modes, sampled actions and behaviour
// log-probabilities, past the end of an epoch. A restarted asynchronous actor relies on it.
TEST(AgentTraining, ActorSeekingBatchNActsAsOneThatDrewTheBatchesBefore) {
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 10;
  auto world = SyntheticWorld::create(wc);
  auto cfg = tinyConfig(*world);
  cfg.workers = 2;
  const std::size_t pool = world->episodes().size();
  const int before = int(2 * pool / std::size_t(cfg.batch_size)) + 1;  // into the third epoch
  Trainer straight(cfg, world->episodes(), factory(world)), seeking(cfg, world->episodes(), factory(world));
  straight.restrictToWorker(1), seeking.restrictToWorker(1);
  std::vector<Trajectory> first;
  for (int i = 0; i < before; ++i) {
    auto t = straight.act();
    if (i == 0) first = std::move(t);
  }
  seeking.seekBatch(before);
  for (int k = 0; k < 2; ++k) {
    const auto a = straight.act(), b = seeking.act();
    ASSERT_EQ(a.size(), std::size_t(cfg.batch_size / 2));
    ASSERT_EQ(a.size(), b.size());
    int sampled_steps = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].episode.id, b[i].episode.id) << "batch " << before + k << ", episode " << i;
      EXPECT_EQ(a[i].mode, b[i].mode);
      ASSERT_EQ(a[i].steps.size(), b[i].steps.size()) << i;
      for (std::size_t t = 0; t < a[i].steps.size(); ++t) {
        EXPECT_EQ(a[i].steps[t].action, b[i].steps[t].action);
        EXPECT_EQ(a[i].steps[t].behaviour_logp, b[i].steps[t].behaviour_logp);
        sampled_steps += a[i].mode == ActMode::kSample;
      }
    }
    EXPECT_GT(sampled_steps, 4) << "nothing was sampled";
  }
  // Not vacuous: batch 0 holds other episodes, and a trainer that did not seek draws it.
  Trainer fresh(cfg, world->episodes(), factory(world));
  fresh.restrictToWorker(1);
  const auto again = fresh.act();
  std::vector<std::string> ids_first, ids_again, ids_late;
  for (const auto& t : first) ids_first.push_back(t.episode.id);
  for (const auto& t : again) ids_again.push_back(t.episode.id);
  seeking.seekBatch(before);
  for (const auto& t : seeking.act()) ids_late.push_back(t.episode.id);
  EXPECT_EQ(ids_first, ids_again);
  EXPECT_NE(ids_first, ids_late);
}
