// The RCM model: masked candidates get probability exactly zero; shared vs separate language
// encoders have the expected parameter sets and really route each task to its own encoder;
// presets and configuration JSON; repeating the orientation values changes the
// parametrisation, not the function; the candidates' arrangement (left/right neighbours) is
// counted as the instructions mean it and reaches the scores only when asked for.
#include "agent/formats/vocabulary.h"
#include "agent/model/candidate_arrangement.h"
#include "agent/model/model.h"

#include "assets/core/error.h"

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

// With orientation_repeat k, a model whose weights on each orientation copy are 1/k of a
// plain model's (the stop embedding's orientation part copied) computes exactly the plain
// model's logits: the repeat only gives the orientation more weights to learn with.
TEST(AgentModel, OrientationRepeatIsAReparametrisation) {
  torch::manual_seed(4);
  const int k = 3, F = 12, D = F - 4;
  auto c = tiny();
  RcmModel plain(c);
  c.orientation_repeat = k;
  RcmModel repeated(c);
  EXPECT_EQ(repeated->inputDim(), F + 4 * (k - 1));
  EXPECT_EQ(repeated->noAction(5).sizes(), (std::vector<int64_t>{5, F + 8}));
  // An F block of `w` along `axis` at `offset` -> the repeated layout.
  auto lift = [&](const torch::Tensor& w, int64_t axis, int64_t offset, bool share) {
    auto before = w.narrow(axis, 0, offset + D);
    auto orient = w.narrow(axis, offset + D, 4) / (share ? double(k) : 1.0);
    std::vector<torch::Tensor> parts = {before};
    for (int j = 0; j < k; ++j) parts.push_back(orient);
    auto rest = w.narrow(axis, offset + F, w.size(axis) - offset - F);
    parts.push_back(rest);
    return torch::cat(parts, axis);
  };
  auto src = plain->named_parameters();
  torch::NoGradGuard no_grad;
  int lifted = 0;
  for (auto& p : repeated->named_parameters()) {
    auto w = src[p.key()];
    if (p.value().sizes() != w.sizes()) {
      const std::string& n = p.key();
      const int64_t axis = w.dim() - 1;
      if (n == "trajectory.cell0.weight_ih")
        w = lift(lift(w, axis, 0, true), axis, F + 4 * (k - 1), true);
      else if (n == "predictor.stop_embedding")
        w = lift(w, 0, 0, false);
      else if (n == "predictor.context_proj.weight")
        w = lift(w, axis, w.size(axis) - F, true);
      else
        w = lift(w, axis, 0, true);
      ++lifted;
    }
    ASSERT_EQ(p.value().sizes(), w.sizes()) << p.key();
    p.value().copy_(w);
  }
  EXPECT_GE(lifted, 4);  // view keys, trajectory input, candidate and context projections, stop
  auto in = inputs(4, 6);
  auto e1 = plain->encode(in.tokens, in.lengths, in.tasks), e2 = repeated->encode(in.tokens, in.lengths, in.tasks);
  auto s1 = plain->initialState(e1), s2 = repeated->initialState(e2);
  auto p1 = torch::zeros({4, F}), p2 = repeated->noAction(4);
  for (int t = 0; t < 3; ++t) {
    auto o1 = plain->step(e1, s1, p1, in.views, in.cands, in.mask);
    auto o2 = repeated->step(e2, s2, p2, in.views, in.cands, in.mask);
    EXPECT_TRUE(torch::allclose(o1.logits, o2.logits, 1e-4, 1e-5)) << "step " << t;
    auto a = torch::tensor({1, 2, 0, 3}, torch::kLong);
    p1 = plain->actionFeature(in.cands, a), p2 = repeated->actionFeature(in.cands, a);
    EXPECT_EQ(p2.size(1), F + 8);
  }
  // Zero or a non-number is a configuration error.
  EXPECT_THROW(modelConfigFromJson({{"orientation_repeat", 0}}, "cfg.json"), emnav::Error);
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
  p.orientation_repeat = 32;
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

TEST(AgentModel, CandidateArrangementCountsNeighboursOnEachSide) {
  // Headings (degrees, positive = right): stop, -100, -60, 10, 50, -170 and a masked +30.
  const std::vector<double> deg = {0, -100, -60, 10, 50, -170, 30};
  const int64_t K = int64_t(deg.size());
  auto orient = torch::zeros({1, K, 4});
  for (int64_t k = 0; k < K; ++k) {
    orient[0][k][0] = std::sin(deg[size_t(k)] * M_PI / 180);
    orient[0][k][1] = std::cos(deg[size_t(k)] * M_PI / 180);
  }
  auto mask = torch::ones({1, K}, torch::kBool);
  mask[0][6] = false;
  auto a = candidateArrangement(orient, mask);
  ASSERT_EQ(a.sizes(), (std::vector<int64_t>{1, K, 4}));
  // (left within 45, right within 45, left within 90, right within 90), counts / 2.
  const std::vector<std::vector<float>> want = {
      {0, 0, 0, 0},        // stop: not a direction
      {0, 0.5, 0.5, 0.5},  // -100: -60 is 40 to its right, -170 is 70 to its left
      {0.5, 0, 0.5, 0.5},  // -60: -100 40 left; 10 is 70 right
      {0, 0.5, 0.5, 0.5},  // 10: 50 40 right, -60 70 left; the masked 30 does not count
      {0.5, 0, 0.5, 0},    // 50: 10 40 left
      {0, 0, 0, 0.5},      // -170: -100 is 70 to its right
      {0, 0, 0, 0}};       // masked
  for (int64_t k = 0; k < K; ++k)
    for (int64_t j = 0; j < 4; ++j)
      EXPECT_FLOAT_EQ(a[0][k][j].item<float>(), want[size_t(k)][size_t(j)]) << k << "," << j;

  // Behind the agent the order is the listener's after turning around: facing back, +170 is
  // the left one and -170 (190) the right one, across the wrap at 180.
  auto back = torch::zeros({1, 3, 4});
  for (auto [k, d] : {std::pair{1, 170.0}, {2, -170.0}}) {
    back[0][k][0] = std::sin(d * M_PI / 180);
    back[0][k][1] = std::cos(d * M_PI / 180);
  }
  auto b = candidateArrangement(back, torch::ones({1, 3}, torch::kBool));
  EXPECT_FLOAT_EQ(b[0][1][1].item<float>(), 0.5f);  // +170 has -170 on its right
  EXPECT_FLOAT_EQ(b[0][1][0].item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(b[0][2][0].item<float>(), 0.5f);  // -170 has +170 on its left
  EXPECT_FLOAT_EQ(b[0][2][1].item<float>(), 0.0f);
}

TEST(AgentModel, CandidateContextReachesOnlyTheScores) {
  auto with = tiny();
  with.candidate_context = true;
  auto plain = paramCounts(tiny()), extra = paramCounts(with);
  EXPECT_EQ(plain.count("predictor.arrangement_proj.weight"), 0u);
  ASSERT_EQ(extra.count("predictor.arrangement_proj.weight"), 1u);
  EXPECT_EQ(extra["predictor.arrangement_proj.weight"], 4 * with.attention_dim);
  EXPECT_EQ(extra.size(), plain.size() + 1);

  // Two candidates with the same features score differently once their neighbours differ.
  torch::manual_seed(3);
  RcmModel m(with);
  auto in = inputs(2, 4);
  in.cands[0][2] = in.cands[0][1];  // the same feature as candidate 1, and 3 too but turned
  in.cands[0][3] = in.cands[0][1];  // 20 degrees to the right
  const double h = std::atan2(in.cands[0][1][8].item<float>(), in.cands[0][1][9].item<float>()) + 20 * M_PI / 180;
  in.cands[0][3][8] = std::sin(h), in.cands[0][3][9] = std::cos(h);
  in.mask[0][2] = false;  // and 2 is masked: 1 has a neighbour on its right, 3 on its left
  auto enc = m->encode(in.tokens, in.lengths, in.tasks);
  auto state = m->initialState(enc);
  auto out = m->step(enc, state, torch::zeros({2, 12}), in.views, in.cands, in.mask);
  EXPECT_TRUE(std::isinf(out.logits[0][2].item<float>()));
  auto arrangement = candidateArrangement(in.cands.narrow(2, 8, 2), in.mask);
  EXPECT_FLOAT_EQ(arrangement[0][1][1].item<float>(), 0.5f);
  EXPECT_FLOAT_EQ(arrangement[0][3][0].item<float>(), 0.5f);
  // Zeroing the arrangement weights gives the plain model's scores back.
  auto scores = out.logits.clone();
  {
    torch::NoGradGuard ng;
    m->named_parameters()["predictor.arrangement_proj.weight"].zero_();
  }
  auto state2 = m->initialState(enc);
  auto out2 = m->step(enc, state2, torch::zeros({2, 12}), in.views, in.cands, in.mask);
  EXPECT_GT((scores[0][1] - out2.logits[0][1]).abs().item<float>(), 1e-6);
  EXPECT_FLOAT_EQ(scores[0][0].item<float>(), out2.logits[0][0].item<float>());  // stop: no arrangement
}

// The encoder runs each LSTM direction on the padded batch (language_encoder.h); it must equal
// torch::nn::LSTM on the packed sequence, with the same parameters: outputs, final states, and
// the gradients of both.
TEST(AgentModel, LanguageEncoderEqualsThePackedLstm) {
  torch::manual_seed(3);
  LanguageEncoder enc(50, 12, 10, 0.0);
  enc->train();
  const auto tokens = torch::randint(2, 50, {5, 9}, torch::kLong);
  const auto lengths = torch::tensor(std::vector<std::int64_t>{9, 4, 1, 7, 3});
  for (std::int64_t b = 0; b < 5; ++b)
    tokens[b].narrow(0, lengths[b].item<std::int64_t>(), 9 - lengths[b].item<std::int64_t>()).zero_();
  const EncodedText mine = enc->forward(tokens, lengths);

  auto lstm = std::dynamic_pointer_cast<torch::nn::LSTMImpl>(enc->named_children()["lstm"]);
  auto embedding = std::dynamic_pointer_cast<torch::nn::EmbeddingImpl>(enc->named_children()["embedding"]);
  ASSERT_TRUE(lstm && embedding);
  namespace rnn = torch::nn::utils::rnn;
  auto packed = rnn::pack_padded_sequence(embedding->forward(tokens), lengths, true, false);
  auto [out, state] = lstm->forward_with_packed_input(packed);
  const auto ref_states = std::get<0>(rnn::pad_packed_sequence(out, true, 0.0, 9));
  const auto& h_n = std::get<0>(state);
  const auto ref_summary = torch::cat({h_n[2], h_n[3]}, 1);
  EXPECT_LT((mine.states - ref_states).abs().max().item<double>(), 1e-6);
  EXPECT_LT((mine.summary - ref_summary).abs().max().item<double>(), 1e-6);
  EXPECT_EQ(mine.states.narrow(1, 4, 5)[1].abs().max().item<double>(), 0.0);  // padding is zero

  // The same loss through both: the same gradient on every parameter.
  const auto weight = torch::randn_like(ref_states);
  auto grads = [&](const torch::Tensor& states, const torch::Tensor& summary) {
    enc->zero_grad();
    ((states * weight).sum() + summary.pow(2).sum()).backward();
    std::vector<torch::Tensor> g;
    for (const auto& p : enc->parameters()) g.push_back(p.grad().clone());
    return g;
  };
  const auto g_ref = grads(ref_states, ref_summary);
  const EncodedText again = enc->forward(tokens, lengths);
  const auto g_mine = grads(again.states, again.summary);
  ASSERT_EQ(g_ref.size(), g_mine.size());
  for (std::size_t i = 0; i < g_ref.size(); ++i)
    EXPECT_LT((g_ref[i] - g_mine[i]).abs().max().item<double>(), 1e-5) << "parameter " << i;
}

// The learner's unroll() is step() T times: the same log-probabilities, values and classifier
// logits, and the same gradients, with candidate counts that differ between steps (padded to
// the largest) and finished rows that only allow stop.
TEST(AgentModel, UnrollEqualsSteppingOneDecisionAtATime) {
  for (const auto& [arrangement, prev_action] : {std::pair{false, true}, {true, true}, {false, false}}) {
    auto c = tiny();
    c.candidate_context = arrangement;
    c.prev_action_input = prev_action;
    torch::manual_seed(7);
    RcmModel m(c);
    m->eval();  // no dropout: both paths must see the same function
    const int T = 4, B = 3, K = 5;
    auto in = inputs(B, K);
    auto views = torch::randn({T, B, 36, 12}), cands = torch::randn({T, B, K, 12});
    auto mask = torch::ones({T, B, K}, torch::kBool);
    mask.index_put_({0, 0, torch::indexing::Slice(3)}, false);  // step 0, row 0: 3 candidates
    mask.index_put_({2, 1, 2}, false);
    mask.index_put_({3, 2, torch::indexing::Slice(1)}, false);  // finished: stop only
    const auto actions = torch::tensor(std::vector<std::int64_t>{1, 2, 4, 3, 0, 1, 4, 1, 2, 2, 3, 0}).view({T, B});

    auto loss = [&](const torch::Tensor& logp, const torch::Tensor& value, const torch::Tensor& env) {
      return logp.gather(2, actions.unsqueeze(2)).sum() + 0.3 * value.sum() + 0.1 * env.pow(2).sum();
    };
    auto grads = [&] {
      std::vector<torch::Tensor> g;
      for (const auto& p : m->parameters()) g.push_back(p.grad().defined() ? p.grad().clone() : torch::zeros_like(p));
      m->zero_grad();
      return g;
    };
    m->zero_grad();
    auto enc = m->encode(in.tokens, in.lengths, in.tasks);
    auto state = m->initialState(enc);
    auto prev = m->noAction(B);
    std::vector<torch::Tensor> logps, values, envs;
    for (int t = 0; t < T; ++t) {
      auto out = m->step(enc, state, prev, views[t], cands[t], mask[t]);
      logps.push_back(out.log_probs), values.push_back(out.value), envs.push_back(out.env_logits);
      prev = m->actionFeature(cands[t], actions[t]);
    }
    const auto ref_logp = torch::stack(logps), ref_value = torch::stack(values), ref_env = torch::stack(envs);
    loss(ref_logp, ref_value, ref_env).backward();
    const auto g_ref = grads();

    auto enc2 = m->encode(in.tokens, in.lengths, in.tasks);
    const UnrolledOutput u = m->unroll(enc2, views, cands, mask, actions);
    ASSERT_EQ(u.log_probs.sizes(), ref_logp.sizes());
    const auto finite = torch::isfinite(ref_logp);
    EXPECT_TRUE(torch::equal(finite, torch::isfinite(u.log_probs)));  // the same candidates masked
    EXPECT_LT((u.log_probs - ref_logp).masked_fill(finite.logical_not(), 0).abs().max().item<double>(), 1e-5);
    EXPECT_LT((u.value - ref_value).abs().max().item<double>(), 1e-5);
    EXPECT_LT((u.env_logits - ref_env).abs().max().item<double>(), 1e-5);
    loss(u.log_probs, u.value, u.env_logits).backward();
    const auto g_mine = grads();
    ASSERT_EQ(g_ref.size(), g_mine.size());
    for (std::size_t i = 0; i < g_ref.size(); ++i)
      EXPECT_LT((g_ref[i] - g_mine[i]).abs().max().item<double>(), 1e-4 * (1 + g_ref[i].abs().max().item<double>()))
          << "parameter " << i << (arrangement ? " with the arrangement" : "")
          << (prev_action ? "" : ", no previous action input");
    EXPECT_GT(g_mine[0].abs().max().item<double>(), 0.0);  // the gradient reaches the encoder
  }
}
