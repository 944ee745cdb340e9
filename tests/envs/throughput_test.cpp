#include "envs/throughput.h"

#include <gtest/gtest.h>

#include "envs/cartpole.h"

namespace ivrl::envs {
namespace {

TEST(Throughput, ReportsTheMedianOfItsRepetitions) {
  VectorEnv env([](int) { return std::make_unique<CartPole>(); }, VectorEnvOptions{4, 1, 0});
  const ThroughputResult result = measure_throughput(env, ThroughputOptions{20000, 3, 0});
  ASSERT_EQ(result.samples.size(), 3U);
  EXPECT_GT(result.agent_steps_per_s, 0);
  EXPECT_LE(result.min_agent_steps_per_s, result.agent_steps_per_s);
  EXPECT_GE(result.max_agent_steps_per_s, result.agent_steps_per_s);
  EXPECT_DOUBLE_EQ(result.frames_per_s, result.agent_steps_per_s);  // CartPole: one tic per step
  EXPECT_GT(result.episodes, 3 * 20000 / 50);                       // random play ends ~every 22 steps
}

TEST(Throughput, RejectsEmptyRuns) {
  VectorEnv env([](int) { return std::make_unique<CartPole>(); }, VectorEnvOptions{1, 1, 0});
  EXPECT_THROW(measure_throughput(env, ThroughputOptions{0, 1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::envs
