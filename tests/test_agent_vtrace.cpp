// V-trace (agent/train/vtrace.h) against a case computed by hand, against n-step returns when the
// actor's policy is the learner's, and its clipping of stale actions.
#include "agent/train/vtrace.h"
#include "assets/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace emnav::agent;

TEST(VTrace, HandComputedThreeSteps) {
  // gamma 0.5; rewards 1, 0, 2; V = 0.5, 1, 0.25; bootstrap 4; pi/mu = 2, 0.5, 1 (rho_bar =
  // c_bar = 1: rho = c = 1, 0.5, 1).
  //   delta_2 = 1 * (2 + 0.5*4 - 0.25) = 3.75              v_2 = 0.25 + 3.75 = 4
  //   delta_1 = 0.5 * (0 + 0.5*0.25 - 1) = -0.4375
  //   v_1 - V_1 = -0.4375 + 0.5*0.5*3.75 = 0.5               v_1 = 1.5
  //   delta_0 = 1 * (1 + 0.5*1 - 0.5) = 1
  //   v_0 - V_0 = 1 + 0.5*1*0.5 = 1.25                       v_0 = 1.75
  //   advantages: 1*(1 + 0.5*1.5 - 0.5) = 1.25; 0.5*(0 + 0.5*4 - 1) = 0.5; 1*(2 + 0.5*4 - 0.25) = 3.75
  const auto r = vtrace({1, 0, 2}, {0.5f, 1, 0.25f}, {std::log(2.0f), std::log(0.5f), 0.0f}, 4.0f, 0.5f);
  ASSERT_EQ(r.vs.size(), 3u);
  EXPECT_NEAR(r.vs[0], 1.75f, 1e-6);
  EXPECT_NEAR(r.vs[1], 1.5f, 1e-6);
  EXPECT_NEAR(r.vs[2], 4.0f, 1e-6);
  EXPECT_NEAR(r.pg_advantages[0], 1.25f, 1e-6);
  EXPECT_NEAR(r.pg_advantages[1], 0.5f, 1e-6);
  EXPECT_NEAR(r.pg_advantages[2], 3.75f, 1e-6);
  EXPECT_NEAR(r.rhos[0], 1.0f, 1e-6);  // clipped at rho_bar
  EXPECT_NEAR(r.rhos[1], 0.5f, 1e-6);
  // A larger rho_bar keeps the first step's weight of 2.
  EXPECT_NEAR(vtrace({1, 0, 2}, {0.5f, 1, 0.25f}, {std::log(2.0f), std::log(0.5f), 0.0f}, 4.0f, 0.5f, 4.0f).rhos[0],
              2.0f, 1e-6);
}

TEST(VTrace, OnPolicyIsTheNStepReturn) {
  const std::vector<float> rewards = {0.3f, -1.0f, 2.0f, 0.0f, 1.0f}, values = {0.1f, 0.7f, -0.2f, 1.5f, 0.4f};
  const float gamma = 0.9f;
  for (float bootstrap : {0.0f, 2.5f}) {
    const auto r = vtrace(rewards, values, std::vector<float>(5, 0.0f), bootstrap, gamma);
    for (int s = 0; s < 5; ++s) {
      double g = std::pow(gamma, 5 - s) * bootstrap;
      for (int t = s; t < 5; ++t) g += std::pow(gamma, t - s) * rewards[std::size_t(t)];
      EXPECT_NEAR(r.vs[std::size_t(s)], g, 1e-5) << s;
      EXPECT_NEAR(r.pg_advantages[std::size_t(s)], g - values[std::size_t(s)], 1e-5) << s;
      EXPECT_EQ(r.rhos[std::size_t(s)], 1.0f);
    }
  }
}

TEST(VTrace, BadInputIsAnError) {
  EXPECT_THROW(vtrace({1, 2}, {0}, {0, 0}, 0, 0.9f), emnav::Error);
  EXPECT_THROW(vtrace({1}, {0}, {0}, 0, 0.9f, 0.0f), emnav::Error);
  EXPECT_TRUE(vtrace({}, {}, {}, 0, 0.9f).vs.empty());
}
