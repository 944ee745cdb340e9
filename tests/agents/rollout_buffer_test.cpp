#include "agents/rollout_buffer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace ivrl::agents {
namespace {

RolloutBuffer make(int steps, int k) {
  RolloutBufferOptions options;
  options.steps = steps;
  options.num_envs = 1;
  options.obs_shape = {2};
  options.num_utilities = k;
  return RolloutBuffer(options);
}

// Adds step t of env 0 with value v and rewards r (K = r.size()).
void put(RolloutBuffer& buffer, int t, std::vector<float> v, std::vector<float> r, float term = 0, float trunc = 0,
         std::vector<float> final_v = {}) {
  const auto k = static_cast<std::int64_t>(v.size());
  if (final_v.empty()) final_v.assign(v.size(), 0.F);
  buffer.add(t, torch::zeros({1, 2}), torch::zeros({1}, torch::kInt64), torch::zeros({1}),
             torch::tensor(v).view({1, k}), torch::tensor(r).view({1, k}), torch::tensor({term}),
             torch::tensor({trunc}), torch::tensor(final_v).view({1, k}));
}

TEST(RolloutBuffer, NStepReturnsWithLambdaOneBootstrapFromTheLastValue) {
  RolloutBuffer buffer = make(3, 1);
  put(buffer, 0, {0.5F}, {1.F});
  put(buffer, 1, {0.5F}, {2.F});
  put(buffer, 2, {0.5F}, {3.F});
  buffer.compute(torch::tensor({{10.F}}), 0.5, 1.0);
  // G_2 = 3 + 0.5·10 = 8; G_1 = 2 + 0.5·8 = 6; G_0 = 1 + 0.5·6 = 4.
  EXPECT_FLOAT_EQ(buffer.returns()[2][0][0].item<float>(), 8.F);
  EXPECT_FLOAT_EQ(buffer.returns()[1][0][0].item<float>(), 6.F);
  EXPECT_FLOAT_EQ(buffer.returns()[0][0][0].item<float>(), 4.F);
  EXPECT_FLOAT_EQ(buffer.advantages()[0][0][0].item<float>(), 3.5F);
}

TEST(RolloutBuffer, TerminationStopsBootstrappingAndTruncationUsesTheFinalValue) {
  RolloutBuffer buffer = make(3, 2);
  put(buffer, 0, {1.F, 0.F}, {1.F, 10.F});
  put(buffer, 1, {1.F, 0.F}, {2.F, 20.F}, /*term=*/1);  // the episode ends here
  put(buffer, 2, {1.F, 0.F}, {3.F, 30.F}, 0, /*trunc=*/1, {4.F, 40.F});
  buffer.compute(torch::tensor({{100.F, 100.F}}), 0.5, 1.0);
  // Step 2 was truncated: G_2 = r + γ·V(final) = (3 + 2, 30 + 20); V(s_T) = 100 is never used.
  EXPECT_FLOAT_EQ(buffer.returns()[2][0][0].item<float>(), 5.F);
  EXPECT_FLOAT_EQ(buffer.returns()[2][0][1].item<float>(), 50.F);
  // Step 1 terminated: G_1 = r alone, per utility.
  EXPECT_FLOAT_EQ(buffer.returns()[1][0][0].item<float>(), 2.F);
  EXPECT_FLOAT_EQ(buffer.returns()[1][0][1].item<float>(), 20.F);
  // Step 0 continues into step 1: G_0 = 1 + 0.5·2 = 2, 10 + 0.5·20 = 20.
  EXPECT_FLOAT_EQ(buffer.returns()[0][0][0].item<float>(), 2.F);
  EXPECT_FLOAT_EQ(buffer.returns()[0][0][1].item<float>(), 20.F);
}

TEST(RolloutBuffer, GaeMatchesTheHandComputedRecursion) {
  RolloutBuffer buffer = make(2, 1);
  put(buffer, 0, {1.F}, {1.F});
  put(buffer, 1, {2.F}, {0.F});
  buffer.compute(torch::tensor({{4.F}}), 0.9, 0.5);
  // δ_1 = 0 + 0.9·4 − 2 = 1.6; A_1 = 1.6. δ_0 = 1 + 0.9·2 − 1 = 1.8; A_0 = 1.8 + 0.9·0.5·1.6 = 2.52.
  EXPECT_NEAR(buffer.advantages()[1][0][0].item<float>(), 1.6F, 1e-6);
  EXPECT_NEAR(buffer.advantages()[0][0][0].item<float>(), 2.52F, 1e-6);
  EXPECT_NEAR(buffer.returns()[0][0][0].item<float>(), 3.52F, 1e-6);
}

TEST(RolloutBuffer, PreallocatesFromTheOptions) {
  RolloutBufferOptions options;
  options.steps = 5;
  options.num_envs = 3;
  options.obs_shape = {4, 84, 84};
  options.pixels = true;
  options.num_utilities = 4;
  const RolloutBuffer buffer(options);
  EXPECT_EQ(buffer.obs().sizes(), torch::IntArrayRef({5, 3, 4, 84, 84}));
  EXPECT_EQ(buffer.obs().scalar_type(), torch::kUInt8);
  EXPECT_EQ(buffer.values().sizes(), torch::IntArrayRef({5, 3, 4}));
}

TEST(RolloutBuffer, EpisodeStartsFollowTheDonesAndTheStartStateIsKept) {
  RolloutBufferOptions options;
  options.steps = 4;
  options.num_envs = 2;
  options.obs_shape = {2};
  options.state_size = 3;
  RolloutBuffer buffer(options);
  // env 0 terminates at step 0 and is truncated at step 3; env 1 is truncated at step 1.
  const float term[4][2] = {{1, 0}, {0, 0}, {0, 0}, {0, 0}};
  const float trunc[4][2] = {{0, 0}, {0, 1}, {0, 0}, {1, 0}};
  for (int t = 0; t < 4; ++t) {
    buffer.add(t, torch::zeros({2, 2}), torch::zeros({2}, torch::kInt64), torch::zeros({2}), torch::zeros({2, 1}),
               torch::zeros({2, 1}), torch::tensor({term[t][0], term[t][1]}), torch::tensor({trunc[t][0], trunc[t][1]}),
               torch::zeros({2, 1}));
  }
  // A step starts an episode when the one before ended; step 0's start is in the stored state already, and
  // step 3's end starts an episode in the next rollout.
  EXPECT_TRUE(torch::equal(buffer.episode_starts(), torch::tensor({{0.F, 0.F}, {1.F, 0.F}, {0.F, 1.F}, {0.F, 0.F}})));
  const torch::Tensor state = torch::arange(6, torch::kFloat32).view({2, 3});
  buffer.record_state(state);
  EXPECT_TRUE(torch::equal(buffer.initial_state(), state));
  EXPECT_FALSE(make(2, 1).initial_state().defined());
  RolloutBuffer memoryless = make(2, 1);
  EXPECT_THROW(memoryless.record_state(state), std::invalid_argument);
}

TEST(RolloutBuffer, ABonusAddsToEveryUtilityBeforeTheReturns) {
  RolloutBuffer buffer = make(2, 2);
  put(buffer, 0, {0.F, 0.F}, {1.F, 2.F}, /*term=*/1);
  put(buffer, 1, {0.F, 0.F}, {3.F, 4.F}, 0, /*trunc=*/1);
  EXPECT_TRUE(torch::equal(buffer.dones(), torch::tensor({{1.F}, {1.F}})));
  buffer.add_bonus(torch::tensor({{0.5F}, {0.25F}}));
  EXPECT_TRUE(torch::equal(buffer.rewards(), torch::tensor({{{1.5F, 2.5F}}, {{3.25F, 4.25F}}})));
  buffer.compute(torch::zeros({1, 2}), 0.9, 1.0);
  // Both steps end their episodes (the truncation's final value is 0): each return is its own reward.
  EXPECT_FLOAT_EQ(buffer.returns()[0][0][1].item<float>(), 2.5F);
  EXPECT_FLOAT_EQ(buffer.returns()[1][0][0].item<float>(), 3.25F);
  EXPECT_THROW(buffer.add_bonus(torch::zeros({2})), std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::agents
