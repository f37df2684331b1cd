// Gradient reversal and the environment classifier: the GRL's backward is exactly -lambda times
// the incoming gradient; with env_loss aware the classifier's gradient reaches the encoder
// unchanged (checked against a hand-derived gradient), with agnostic reversed and scaled.
#include "agent/model/env_classifier.h"
#include "agent/model/grl.h"
#include "agent/train/actor.h"
#include "agent/train/learner.h"
#include "agent/train/synthetic_world.h"

#include <gtest/gtest.h>

using namespace emnav::agent;

TEST(AgentGrl, ForwardIsIdentityBackwardIsMinusLambda) {
  torch::manual_seed(3);
  auto x = torch::randn({5, 7}, torch::requires_grad());
  auto y = gradientReversal(x, 1.3);
  EXPECT_TRUE(torch::equal(y, x));
  auto g = torch::randn({5, 7});
  y.backward(g);
  EXPECT_TRUE(torch::equal(x.grad(), g * -1.3));
  // Another lambda, and composition with ops after it.
  auto x2 = torch::randn({3}, torch::requires_grad());
  (gradientReversal(x2, 0.5) * 2.0).sum().backward();
  EXPECT_TRUE(torch::equal(x2.grad(), torch::full({3}, -1.0f)));
}

namespace {

// dCE/dz of logits = W2 relu(W1 z + b1) + b2, mean over the batch, written out by hand.
torch::Tensor explicitClassifierGradient(EnvClassifier& c, const torch::Tensor& z, const torch::Tensor& labels) {
  torch::NoGradGuard ng;
  auto params = c->named_parameters();
  auto W1 = params["fc1.weight"], b1 = params["fc1.bias"], W2 = params["fc2.weight"], b2 = params["fc2.bias"];
  auto pre = z.matmul(W1.t()) + b1;
  auto a = pre.clamp_min(0);
  auto logits = a.matmul(W2.t()) + b2;
  auto dlogits = (torch::softmax(logits, 1) - torch::one_hot(labels, logits.size(1)).to(torch::kFloat)) / z.size(0);
  auto da = dlogits.matmul(W2);
  auto dpre = da * (pre > 0).to(torch::kFloat);
  return dpre.matmul(W1);
}

torch::Tensor classifierGradient(EnvLoss mode, torch::Tensor z, const torch::Tensor& labels,
                                 torch::Tensor* explicit_grad) {
  torch::manual_seed(11);
  EnvClassifier c(16, 128, 4, mode, 1.3);
  auto zz = z.detach().clone().requires_grad_(true);
  torch::nn::functional::cross_entropy(c->forward(zz), labels).backward();
  *explicit_grad = explicitClassifierGradient(c, z, labels);
  return zz.grad();
}

}  // namespace

TEST(AgentGrl, AwareGradientUnchangedAgnosticReversed) {
  torch::manual_seed(5);
  auto z = torch::randn({8, 16});
  auto labels = torch::tensor({0, 1, 2, 3, 0, 1, 2, 3}, torch::kLong);
  torch::Tensor ex_aware, ex_agn;
  auto g_aware = classifierGradient(EnvLoss::kAware, z, labels, &ex_aware);
  auto g_agn = classifierGradient(EnvLoss::kAgnostic, z, labels, &ex_agn);
  ASSERT_GT(ex_aware.abs().max().item<float>(), 1e-4);
  EXPECT_TRUE(torch::allclose(g_aware, ex_aware, 1e-5, 1e-7));
  EXPECT_TRUE(torch::allclose(g_agn, ex_agn * -1.3, 1e-5, 1e-7));
}

// Through the whole model: with only the environment loss, every parameter below z_t gets
// -lambda times the aware model's gradient, and the classifier's own gradient is the same.
TEST(AgentGrl, ReversalReachesTheEncodersThroughTheModel) {
  SyntheticWorldConfig wc;
  wc.episodes_per_house = 4;
  auto world = SyntheticWorld::create(wc);
  ModelConfig mc;
  mc.vocab_size = world->vocabulary().size();
  mc.feature_dim = wc.feature_dim;
  mc.embedding_dim = 16, mc.encoder_hidden = 16, mc.decoder_hidden = 24, mc.attention_dim = 16;
  mc.num_houses = wc.houses;
  LearnerConfig lc;
  lc.bc_weight = 0, lc.rl_weight = 0, lc.env_weight = 1;

  // One batch of trajectories, teacher-forced.
  Actor actor(mc, 1);
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Environment*> ptrs;
  for (int i = 0; i < 8; ++i) envs.push_back(world->makeEnvironment()), ptrs.push_back(envs.back().get());
  auto batch = actor.run(ptrs, world->episodes(), std::vector<ActMode>(8, ActMode::kTeacher), 10);

  auto gradients = [&](EnvLoss mode) {
    mc.env_loss = mode;
    torch::manual_seed(21);
    Learner learner(RcmModel(mc), lc);
    learner.model()->zero_grad();
    learner.loss(batch).backward();
    std::map<std::string, torch::Tensor> g;
    for (auto& p : learner.model()->named_parameters())
      g[p.key()] = p.value().grad().defined() ? p.value().grad().clone() : torch::zeros_like(p.value());
    return g;
  };
  auto aware = gradients(EnvLoss::kAware), agnostic = gradients(EnvLoss::kAgnostic);
  ASSERT_EQ(aware.size(), agnostic.size());
  int below = 0;
  for (auto& [name, ga] : aware) {
    auto gn = agnostic.at(name);
    if (name.rfind("env_classifier.", 0) == 0) {
      EXPECT_TRUE(torch::allclose(gn, ga, 1e-5, 1e-8)) << name;
    } else {
      EXPECT_TRUE(torch::allclose(gn, ga * -1.3, 1e-4, 1e-8)) << name;
      if (ga.abs().max().item<float>() > 0) ++below;
    }
  }
  // The gradient really reaches the language encoder and the trajectory encoder.
  EXPECT_GT(aware.at("encoder.embedding.weight").abs().max().item<float>(), 0);
  EXPECT_GT(aware.at("trajectory.cell0.weight_ih").abs().max().item<float>(), 0);
  EXPECT_GT(below, 10);
}
