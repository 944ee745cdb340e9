#include "agents/running_moments.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "agents/archive.h"
#include "core/error.h"

namespace ivrl::agents {
namespace {

TEST(RunningMoments, BatchesMergeToTheMomentsOfTheirConcatenation) {
  RunningMoments moments({2});
  const torch::Tensor a = torch::tensor({{1.0, 10.0}, {3.0, 10.0}}, torch::kFloat64);
  const torch::Tensor b = torch::tensor({{5.0, 20.0}, {7.0, 20.0}, {9.0, 30.0}}, torch::kFloat64);
  moments.update(a);
  moments.update(b);
  // Column 0: 1, 3, 5, 7, 9 → mean 5, population variance (16 + 4 + 0 + 4 + 16) / 5 = 8.
  // Column 1: 10, 10, 20, 20, 30 → mean 18, variance (64 + 64 + 4 + 4 + 144) / 5 = 56.
  EXPECT_DOUBLE_EQ(moments.mean()[0].item<double>(), 5.0);
  EXPECT_DOUBLE_EQ(moments.mean()[1].item<double>(), 18.0);
  EXPECT_NEAR(moments.var()[0].item<double>(), 8.0, 1e-12);
  EXPECT_NEAR(moments.var()[1].item<double>(), 56.0, 1e-12);
  EXPECT_EQ(moments.count(), 5.0);
}

TEST(RunningMoments, StartsAtZeroMeanUnitVarianceAndIgnoresEmptyBatches) {
  RunningMoments moments({});
  EXPECT_EQ(moments.mean().item<double>(), 0.0);
  EXPECT_EQ(moments.var().item<double>(), 1.0);
  moments.update(torch::empty({0}));
  EXPECT_EQ(moments.count(), 0.0);
  moments.update(torch::tensor({2.F, 4.F}));  // float input, merged in double
  EXPECT_DOUBLE_EQ(moments.mean().item<double>(), 3.0);
  EXPECT_DOUBLE_EQ(moments.var().item<double>(), 1.0);
}

TEST(RunningMoments, SavesAndLoadsExactly) {
  RunningMoments moments({3});
  moments.update(torch::rand({4, 3}));
  Archive archive;
  moments.save(archive);
  RunningMoments restored({3});
  restored.load(archive);
  EXPECT_TRUE(torch::equal(restored.mean(), moments.mean()));
  EXPECT_TRUE(torch::equal(restored.var(), moments.var()));
  EXPECT_EQ(restored.count(), 4.0);
  RunningMoments other({2});
  EXPECT_THROW(other.load(archive), CheckpointError);
}

TEST(RunningMoments, ForgettingWeightsEarlierBatchesLess) {
  RunningMoments moments({}, 0.5);
  moments.update(torch::tensor({0.0, 0.0}, torch::kFloat64));  // weight 2, then 1 after the next update
  moments.update(torch::tensor({3.0, 3.0}, torch::kFloat64));  // weight 2
  // Rows 0 (weight 1) and 3 (weight 2): mean 2, variance (1·4 + 2·1) / 3 = 2.
  EXPECT_DOUBLE_EQ(moments.mean().item<double>(), 2.0);
  EXPECT_NEAR(moments.var().item<double>(), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(moments.count(), 3.0);
  EXPECT_THROW(RunningMoments({}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::agents
