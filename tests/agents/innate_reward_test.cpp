#include "agents/innate_reward.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

namespace ivrl::agents {
namespace {

TEST(InnateReward, IsTheWeightedSumPerSample) {
  const torch::Tensor w = torch::tensor({0.1F, 0.2F, 0.3F, 0.4F, 1.F, 0.F, 0.F, 0.F}).view({2, 4});
  const torch::Tensor u = torch::tensor({1.F, -2.F, 3.F, 0.5F, 7.F, 100.F, -5.F, 2.F}).view({2, 4});
  const torch::Tensor r = innate_reward(w, u);
  ASSERT_EQ(r.sizes(), torch::IntArrayRef({2}));
  EXPECT_FLOAT_EQ(r[0].item<float>(), 0.1F - 0.4F + 0.9F + 0.2F);
  EXPECT_FLOAT_EQ(r[1].item<float>(), 7.F);
}

TEST(InnateReward, FixedBaselineWeightsAverageTheUtilities) {
  const torch::Tensor w = fixed_weights(4, 0.25).expand({3, 4});
  const torch::Tensor u = torch::arange(12, torch::kFloat32).view({3, 4});
  const torch::Tensor r = innate_reward(w, u);
  EXPECT_FLOAT_EQ(r[0].item<float>(), 1.5F);
  EXPECT_FLOAT_EQ(r[2].item<float>(), 0.25F * (8 + 9 + 10 + 11));
}

TEST(InnateReward, ShapeMismatchIsRejected) {
  EXPECT_THROW(innate_reward(torch::ones({2, 3}), torch::ones({2, 4})), c10::Error);
  EXPECT_THROW(fixed_weights(0, 0.25), c10::Error);
}

TEST(InnateReward, GradientFlowsToTheWeightsOnly) {
  const torch::Tensor w = torch::full({1, 2}, 0.5F, torch::requires_grad());
  const torch::Tensor u = torch::tensor({{2.F, -1.F}});
  innate_reward(w, u).sum().backward();
  EXPECT_FLOAT_EQ(w.grad()[0][0].item<float>(), 2.F);
  EXPECT_FLOAT_EQ(w.grad()[0][1].item<float>(), -1.F);
}

}  // namespace
}  // namespace ivrl::agents
