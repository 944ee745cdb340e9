#include "agents/run_memory.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "envs/registry.h"

namespace ivrl::agents {
namespace {

envs::EnvSpec pixels(int channels) {
  envs::EnvSpec spec;
  spec.obs_type = envs::ObsType::kPixels;
  spec.obs_shape = {channels, 84, 84};
  spec.num_actions = 8;
  return spec;
}

TEST(RunMemory, TheReplayBufferIsCountedPerSlot) {
  TrainConfig config;
  config.algo = "dqn";
  config.env.name = "defend_the_center";
  config.dqn.buffer_size = 1000000;
  envs::EnvSpec spec = pixels(4);
  spec.frame_stack = 4;  // what the frame pipeline says: the buffer stores one frame per slot
  spec.utilities.resize(4);
  const MemoryEstimate estimate = estimate_run_memory(config, spec);
  // One 84x84 frame per slot plus action, reward and flags: 7065 bytes (the utilities are not stored).
  EXPECT_EQ(estimate.buffer, 1000000ULL * 7065ULL);
  EXPECT_GT(estimate.total(), estimate.buffer);
  EXPECT_NE(estimate.describe("replay buffer").find("replay buffer 7.1 GB"), std::string::npos);
}

TEST(RunMemory, ARunThatCannotFitIsRefusedWithWhatToLower) {
  TrainConfig config;
  config.algo = "ppo";
  config.env.name = "defend_the_center";
  config.num_envs = 4096;
  config.ac.n_steps = 128;
  try {
    check_run_memory(config, pixels(4), 1ULL << 30);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("more than the 1.1 GB of memory available"), std::string::npos) << message;
    EXPECT_NE(message.find("--num-envs (now 4096)"), std::string::npos) << message;
  }
  config.num_envs = 8;
  EXPECT_NO_THROW(check_run_memory(config, pixels(4), 8ULL << 30));
}

}  // namespace
}  // namespace ivrl::agents
