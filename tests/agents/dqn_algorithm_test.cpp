// The DQN family's update schedule: updates are counted in agent steps, whatever the number of envs.

#include "agents/dqn_algorithm.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "agents/training_loop.h"
#include "envs/cartpole.h"
#include "networks/device.h"

namespace ivrl::agents {
namespace {

TrainConfig small_cartpole(int num_envs, int train_freq, int gradient_steps) {
  TrainConfig config;
  config.algo = "dqn";
  config.env.name = "cartpole";
  config.num_envs = num_envs;
  config.steps = 80;
  config.log_interval = 1000;
  config.dqn.train_freq = train_freq;
  config.dqn.gradient_steps = gradient_steps;
  config.dqn.learning_starts = 16;
  config.dqn.batch_size = 4;
  config.dqn.buffer_size = 1000;
  config.dqn.mlp_hidden = {8};
  config.dqn.hidden = 0;
  config.apply_algorithm();
  return config;
}

std::int64_t updates_after_run(const TrainConfig& config) {
  networks::configure_torch(1);
  const envs::CartPole probe;
  TrainingLoop loop(config, std::make_unique<DqnAlgorithm>(config, probe.spec(), config.num_envs, torch::kCPU));
  loop.run(LoopHooks{});
  EXPECT_EQ(loop.steps(), 80);
  return loop.updates();
}

// Issue 12, bug 3: with 8 envs a vector step adds 8 agent steps, so train_freq 4 means two rounds per vector
// step: rounds at 16, 20, ..., 80 agent steps = 17 (one per vector step, the old schedule, gave 9).
TEST(DqnAlgorithm, TrainFreqCountsAgentStepsWithManyEnvs) {
  EXPECT_EQ(updates_after_run(small_cartpole(8, 4, 1)), 17);
  EXPECT_EQ(updates_after_run(small_cartpole(8, 4, 2)), 34);
  EXPECT_EQ(updates_after_run(small_cartpole(1, 4, 1)), 17);  // one env: the same count, one step at a time
  EXPECT_EQ(updates_after_run(small_cartpole(8, 16, 1)), 5);  // 16, 32, 48, 64, 80
}

}  // namespace
}  // namespace ivrl::agents
