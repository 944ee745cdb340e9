#include "envs/cartpole.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ivrl::envs {
namespace {

using P = CartPolePhysics;

struct Obs {
  std::vector<std::uint8_t> bytes = std::vector<std::uint8_t>(4 * sizeof(float));
  ObsSlot slot() { return ObsSlot(bytes.data(), bytes.size()); }
  float operator[](int i) { return obs_values(slot())[i]; }
};

TEST(CartPole, SpecDescribesVectorObservationActionsAndUtilities) {
  CartPole env;
  const EnvSpec& spec = env.spec();
  EXPECT_EQ(spec.obs_type, ObsType::kVector);
  EXPECT_EQ(spec.obs_shape, std::vector<int>{4});
  EXPECT_EQ(spec.obs_bytes(), 16U);
  EXPECT_EQ(spec.num_actions, 2);
  EXPECT_EQ(spec.utility_names(), (std::vector<std::string>{"alive", "centered", "upright"}));
  EXPECT_EQ(spec.max_episode_tics, 500);
}

TEST(CartPole, PushRightFromRestMatchesHandDerivedDynamics) {
  // At rest with θ = 0: temp = F/M = 100/11, θ̈ = −temp / (l(4/3 − m/M)) = −600/41, ẍ = temp + m l (600/41)/M
  // = 400/41. Euler: ẋ' = τ·400/41 = 8/41, θ̇' = −τ·600/41 = −12/41, positions unchanged.
  const CartPoleState next = cartpole_dynamics(CartPoleState{}, 1);
  EXPECT_DOUBLE_EQ(next.x, 0.0);
  EXPECT_DOUBLE_EQ(next.x_dot, 8.0 / 41.0);
  EXPECT_DOUBLE_EQ(next.theta, 0.0);
  EXPECT_DOUBLE_EQ(next.theta_dot, -12.0 / 41.0);
  const CartPoleState left = cartpole_dynamics(CartPoleState{}, 0);
  EXPECT_DOUBLE_EQ(left.x_dot, -8.0 / 41.0);
  EXPECT_DOUBLE_EQ(left.theta_dot, 12.0 / 41.0);
}

TEST(CartPole, TiltedMovingStateMatchesTheEquations) {
  // x = 0.1, ẋ = −0.2, θ = 0.1, θ̇ = 0.3, push left; evaluated with Gymnasium's formulas in double precision.
  const CartPoleState next = cartpole_dynamics(CartPoleState{0.1, -0.2, 0.1, 0.3}, 0);
  EXPECT_NEAR(next.x, 0.096, 1e-15);
  EXPECT_NEAR(next.x_dot, -0.39639456486090807, 1e-14);
  EXPECT_NEAR(next.theta, 0.106, 1e-15);
  EXPECT_NEAR(next.theta_dot, 0.6224711396060209, 1e-14);
}

TEST(CartPole, GravityTipsAnUnbalancedPoleFurther) {
  CartPoleState state{0, 0, 0.05, 0};
  for (int i = 0; i < 10; ++i) {
    // Alternating pushes cancel on average; gravity alone must grow θ.
    state = cartpole_dynamics(state, i % 2);
  }
  EXPECT_GT(state.theta, 0.05);
}

TEST(CartPole, ResetIsSeededAndSmall) {
  CartPole a;
  CartPole b;
  Obs oa;
  Obs ob;
  a.reset(123, oa.slot());
  b.reset(123, ob.slot());
  EXPECT_EQ(oa.bytes, ob.bytes);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(oa[i], -0.05F);
    EXPECT_LE(oa[i], 0.05F);
  }
  b.reset(124, ob.slot());
  EXPECT_NE(oa.bytes, ob.bytes);
}

TEST(CartPole, StepWritesStateRewardAndUtilities) {
  CartPole env;
  Obs obs;
  env.reset(0, obs.slot());
  env.set_state(CartPoleState{1.2, 0, 0.1, 0});
  const StepResult result = env.step(1, obs.slot());
  const CartPoleState& s = env.state();
  EXPECT_FLOAT_EQ(obs[0], static_cast<float>(s.x));
  EXPECT_FLOAT_EQ(obs[1], static_cast<float>(s.x_dot));
  EXPECT_FLOAT_EQ(obs[2], static_cast<float>(s.theta));
  EXPECT_FLOAT_EQ(obs[3], static_cast<float>(s.theta_dot));
  EXPECT_FLOAT_EQ(result.reward, 1.F);
  EXPECT_FLOAT_EQ(result.utilities[0], 1.F);
  EXPECT_FLOAT_EQ(result.utilities[1], static_cast<float>(1.0 - s.x / 2.4));
  EXPECT_FLOAT_EQ(result.utilities[2], static_cast<float>(1.0 - s.theta / P::kThetaThreshold));
  EXPECT_FALSE(result.done());
}

TEST(CartPole, TerminatesPastTheTrackEdgeWithRewardAndStats) {
  CartPole env;
  Obs obs;
  env.reset(0, obs.slot());
  env.set_state(CartPoleState{2.39, 1.0, 0, 0});  // x' = 2.39 + 0.02 = 2.41 > 2.4
  const StepResult result = env.step(1, obs.slot());
  EXPECT_TRUE(result.terminated);
  EXPECT_FALSE(result.truncated);
  EXPECT_FLOAT_EQ(result.reward, 1.F);
  EXPECT_FLOAT_EQ(result.utilities[1], 0.F);  // clamped at the edge
  EXPECT_EQ(result.episode.length_steps, 1);
  EXPECT_DOUBLE_EQ(result.episode.score, 1.0);
}

TEST(CartPole, TerminatesPastTwelveDegrees) {
  CartPole env;
  Obs obs;
  env.reset(0, obs.slot());
  const double just_inside = P::kThetaThreshold - 0.001;
  env.set_state(CartPoleState{0, 0, just_inside, 0.0});
  EXPECT_FALSE(env.step(0, obs.slot()).done());          // θ' = θ (Euler uses the old θ̇ = 0)
  env.set_state(CartPoleState{0, 0, just_inside, 0.1});  // θ' = θ + 0.002 > 12°
  EXPECT_TRUE(env.step(0, obs.slot()).terminated);
  env.set_state(CartPoleState{0, 0, -just_inside, -0.1});
  EXPECT_TRUE(env.step(1, obs.slot()).terminated);
}

TEST(CartPole, TruncatesAtMaxSteps) {
  CartPole env(CartPoleConfig{5});
  Obs obs;
  env.reset(1, obs.slot());
  for (int i = 1; i <= 4; ++i) ASSERT_FALSE(env.step(i % 2, obs.slot()).done());
  const StepResult last = env.step(1, obs.slot());
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_EQ(last.episode.length_steps, 5);
  EXPECT_EQ(last.episode.length_tics, 5);
  EXPECT_DOUBLE_EQ(last.episode.score, 5.0);
}

TEST(CartPole, DefaultTruncationIsFiveHundredSteps) {
  CartPole env;
  Obs obs;
  env.reset(2, obs.slot());
  int steps = 0;
  StepResult result;
  do {
    // A simple balancing controller: push toward the side the pole leans to.
    const CartPoleState& s = env.state();
    result = env.step(s.theta + 0.5 * s.theta_dot > 0 ? 1 : 0, obs.slot());
    ++steps;
  } while (!result.done());
  EXPECT_EQ(steps, 500);
  EXPECT_TRUE(result.truncated);
}

}  // namespace
}  // namespace ivrl::envs
