#include "agents/innate_reward.h"

#include <gtest/gtest.h>

namespace ivrl::agents {
namespace {

TEST(InnateReward, IsTheWeightedSum) {
  const float w[4] = {0.1F, 0.2F, 0.3F, 0.4F};
  const float u[4] = {1.F, -2.F, 3.F, 0.5F};
  double expected = 0;  // the float weights times the float utilities, summed in double
  for (int k = 0; k < 4; ++k) expected += static_cast<double>(w[k]) * static_cast<double>(u[k]);
  EXPECT_DOUBLE_EQ(innate_reward(w, u, 4), expected);
  EXPECT_NEAR(innate_reward(w, u, 4), 0.8, 1e-6);
  EXPECT_DOUBLE_EQ(innate_reward(w, u, 0), 0.0);
  const float one_hot[3] = {0.F, 1.F, 0.F};
  const float big[3] = {1e30F, 7.F, -1e30F};
  EXPECT_DOUBLE_EQ(innate_reward(one_hot, big, 3), 7.0);  // a zero weight removes a utility entirely
}

TEST(InnateReward, FixedBaselineWeightsAverageTheUtilities) {
  const float w[4] = {0.25F, 0.25F, 0.25F, 0.25F};
  const float u[4] = {8.F, 9.F, 10.F, 11.F};
  EXPECT_DOUBLE_EQ(innate_reward(w, u, 4), 9.5);
}

TEST(InnateReward, TheRuleComesFromTheConfigOnceAndIvAgentsAlwaysWeigh) {
  EXPECT_EQ(reward_rule("fixed", false), RewardRule::kWeighted);
  EXPECT_EQ(reward_rule("native", false), RewardRule::kNative);
  EXPECT_EQ(reward_rule("native", true), RewardRule::kWeighted);
  const float w[2] = {0.5F, 0.5F};
  const float u[2] = {2.F, 4.F};
  EXPECT_DOUBLE_EQ(step_reward(RewardRule::kWeighted, -1.F, w, u, 2), 3.0);
  EXPECT_DOUBLE_EQ(step_reward(RewardRule::kNative, -1.F, w, u, 2), -1.0);
}

}  // namespace
}  // namespace ivrl::agents
