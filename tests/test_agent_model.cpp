// The RCM model: masked candidates get probability exactly zero; shared vs separate language
// encoders have the expected parameter sets and really route each task to its own encoder;
// presets and configuration JSON.
#include "agent/model.h"
#include "agent/vocabulary.h"

#include "assets/error.h"

#include <gtest/gtest.h>

using namespace emnav::agent;

namespace {

ModelConfig tiny() {
  ModelConfig c;
  c.vocab_size = 20;
  c.feature_dim = 12;
  c.embedding_dim = 8, c.encoder_hidden = 8, c.decoder_hidden = 16, c.attention_dim = 8;
  c.num_houses = 3;
  return c;
}

struct Inputs {
  torch::Tensor tokens, lengths, tasks, views, cands, mask;
};

Inputs inputs(int B, int K) {
  Inputs in;
  in.tokens = torch::randint(2, 20, {B, 7}, torch::kLong);
  in.lengths = torch::full({B}, 7, torch::kLong);
  in.lengths[1] = 3;
  in.tokens.index_put_({1, torch::indexing::Slice(3)}, 0);
  in.tasks = torch::arange(B, torch::kLong) % 2;
  in.views = torch::randn({B, 36, 12});
  in.cands = torch::randn({B, K, 12});
  in.mask = torch::ones({B, K}, torch::kBool);
  return in;
}

std::map<std::string, int64_t> paramCounts(const ModelConfig& c) {
  RcmModel m(c);
  std::map<std::string, int64_t> out;
  for (auto& p : m->named_parameters()) out[p.key()] = p.value().numel();
  return out;
}

}  // namespace

TEST(AgentModel, MaskedCandidatesGetZeroProbability) {
  torch::manual_seed(1);
  RcmModel m(tiny());
  auto in = inputs(4, 6);
  in.mask.index_put_({0, 2}, false);
  in.mask.index_put_({0, 5}, false);
  in.mask.index_put_({2, torch::indexing::Slice(1)}, false);  // only stop left
  auto enc = m->encode(in.tokens, in.lengths, in.tasks);
  auto state = m->initialState(enc);
  auto out = m->step(enc, state, torch::zeros({4, 12}), in.views, in.cands, in.mask);
  auto p = out.log_probs.exp();
  EXPECT_EQ(p[0][2].item<float>(), 0.0f);
  EXPECT_EQ(p[0][5].item<float>(), 0.0f);
  EXPECT_GT(p[0][1].item<float>(), 0.0f);
  EXPECT_EQ(p[2][0].item<float>(), 1.0f);
  for (int b = 0; b < 4; ++b) EXPECT_NEAR(p[b].sum().item<float>(), 1.0f, 1e-5);
  // Unmasked rows: every candidate has a positive probability.
  EXPECT_GT(p[1].min().item<float>(), 0.0f);
  // Gradients stay finite through the masked softmax.
  out.log_probs.gather(1, torch::tensor({1, 0, 0, 3}, torch::kLong).unsqueeze(1)).sum().backward();
  for (auto& q : m->parameters())
    if (q.grad().defined()) {
      EXPECT_TRUE(torch::isfinite(q.grad()).all().item<bool>());
    }
}

TEST(AgentModel, SharedAndSeparateEncodersParameterSets) {
  auto c = tiny();
  auto shared = paramCounts(c);
  c.separate_encoders = true;
  auto separate = paramCounts(c);
  int64_t enc_count = 0, enc_names = 0;
  for (auto& [k, n] : shared) {
    if (k.rfind("encoder.", 0) == 0) {
      const std::string rest = k.substr(8);
      EXPECT_EQ(separate.count("encoder_vln." + rest), 1u) << rest;
      EXPECT_EQ(separate.count("encoder_ndh." + rest), 1u) << rest;
      EXPECT_EQ(separate.at("encoder_vln." + rest), n);
      enc_count += n, ++enc_names;
    } else {
      EXPECT_EQ(separate.at(k), n) << k;  // everything else is the same
    }
  }
  // embedding + 2 layers x 2 directions x (w_ih, w_hh, b_ih, b_hh)
  EXPECT_EQ(enc_names, 1 + 2 * 2 * 4);
  EXPECT_EQ(enc_count, 20 * 8 + 2 * (4 * 8 * (8 + 8) + 2 * 4 * 8) + 2 * (4 * 8 * (16 + 8) + 2 * 4 * 8));
  EXPECT_EQ(separate.size(), shared.size() + enc_names);
  int64_t total_shared = 0, total_sep = 0;
  for (auto& [k, n] : shared) total_shared += n;
  for (auto& [k, n] : separate) total_sep += n;
  EXPECT_EQ(total_sep, total_shared + enc_count);
}

TEST(AgentModel, SeparateEncodersRouteEachTaskToItsOwn) {
  auto c = tiny();
  c.separate_encoders = true;
  torch::manual_seed(2);
  RcmModel m(c);
  auto in = inputs(4, 5);  // tasks 0 1 0 1
  auto run = [&] {
    torch::NoGradGuard ng;
    auto enc = m->encode(in.tokens, in.lengths, in.tasks);
    auto state = m->initialState(enc);
    return m->step(enc, state, torch::zeros({4, 12}), in.views, in.cands, in.mask).logits;
  };
  auto before = run();
  {
    torch::NoGradGuard ng;
    for (auto& p : m->named_parameters())
      if (p.key().rfind("encoder_ndh.", 0) == 0) p.value().mul_(0.5);
  }
  auto after = run();
  EXPECT_TRUE(torch::equal(before[0], after[0]));  // VLN rows unchanged
  EXPECT_TRUE(torch::equal(before[2], after[2]));
  EXPECT_FALSE(torch::allclose(before[1], after[1]));  // NDH rows changed
}

TEST(AgentModel, EnvLossNoneHasNoClassifier) {
  auto c = tiny();
  c.env_loss = EnvLoss::kNone;
  for (auto& [k, n] : paramCounts(c)) EXPECT_NE(k.rfind("env_classifier.", 0), 0u) << k;
  c.env_loss = EnvLoss::kAgnostic;
  EXPECT_EQ(paramCounts(c).at("env_classifier.fc2.weight"), 3 * 128);
}

TEST(AgentModel, PresetsAndConfigJson) {
  auto p = ModelConfig::fromPreset("paper");
  EXPECT_EQ(p.feature_dim, 2052);
  EXPECT_EQ(p.embedding_dim, 300);
  EXPECT_EQ(p.encoder_hidden, 256);
  EXPECT_EQ(p.decoder_hidden, 512);
  EXPECT_EQ(p.attention_dim, 128);
  EXPECT_THROW(ModelConfig::fromPreset("huge"), emnav::Error);
  p.env_loss = EnvLoss::kAware;
  p.separate_encoders = true;
  auto back = modelConfigFromJson(toJson(p), "test");
  EXPECT_EQ(toJson(back), toJson(p));
  EXPECT_THROW(modelConfigFromJson({{"embeding_dim", 3}}, "cfg.json"), emnav::Error);
  EXPECT_THROW(modelConfigFromJson({{"env_loss", "sometimes"}}, "cfg.json"), emnav::Error);
  TrainConfig t;
  t.batch_size = 7;
  EXPECT_EQ(trainConfigFromJson(toJson(t), "x").batch_size, 7);
}

TEST(AgentModel, VocabularyIds) {
  Vocabulary v = Vocabulary::build({tokenize("Go left. Go right!"), tokenize("go LEFT")}, 2);
  EXPECT_EQ(v.id("<pad>"), Vocabulary::kPad);
  EXPECT_EQ(v.id("go"), 2);  // most frequent first
  EXPECT_EQ(v.id("left"), 3);
  EXPECT_EQ(v.id("right"), Vocabulary::kUnk);  // seen once
  EXPECT_EQ(v.size(), 4);
  EXPECT_EQ(tokenize("Go left."), (std::vector<std::string>{"go", "left", "."}));
  auto back = Vocabulary::fromJson(v.toJson(), "vocab.json");
  EXPECT_EQ(back.words(), v.words());
  EXPECT_THROW(Vocabulary({"a", "a"}), emnav::Error);
}
