#include "agents/run_memory.h"

#include <gtest/gtest.h>

#include <limits>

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

// DQN on Defend the Center with a replay buffer of a million slots.
TrainConfig million_slot_dqn() {
  TrainConfig config;
  config.algo = "dqn";
  config.env.name = "defend_the_center";
  config.dqn.buffer_size = 1000000;
  return config;
}

// 4 stacked 84x84 gray frames, as the frame pipeline says: the buffer stores one frame per slot.
envs::EnvSpec stacked_pixels() {
  envs::EnvSpec spec = pixels(4);
  spec.frame_stack = 4;
  spec.utilities.resize(4);
  return spec;
}

TEST(RunMemory, TheReplayBufferIsCountedPerSlot) {
  TrainConfig config = million_slot_dqn();
  const envs::EnvSpec spec = stacked_pixels();
  const MemoryEstimate estimate = estimate_run_memory(config, spec);
  // One 84x84 frame per slot plus action, reward and flags: 7065 bytes (the utilities are not stored).
  EXPECT_EQ(estimate.buffer, 1000000ULL * 7065ULL);
  EXPECT_GT(estimate.total(), estimate.buffer);
  EXPECT_NE(estimate.describe("replay buffer").find("replay buffer 7.1 GB"), std::string::npos);
}

// Writing a checkpoint holds the buffer three times (itself, the archive's copy, state.pt's bytes), and so
// does a resume: a run that fits only until its first checkpoint is refused at the start.
TEST(RunMemory, ACheckpointOfTheReplayBufferIsCountedTwiceMore) {
  TrainConfig config = million_slot_dqn();
  const envs::EnvSpec spec = stacked_pixels();
  const MemoryEstimate with = estimate_run_memory(config, spec);
  EXPECT_EQ(with.checkpoint, 2 * with.buffer);
  EXPECT_NE(with.describe("replay buffer").find(" + checkpoint copies 14.1 GB = "), std::string::npos)
      << with.describe("replay buffer");
  try {
    check_run_memory(config, spec, 16000000000ULL);  // the buffer fits, its checkpoint does not
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lower dqn.buffer_size (now 1000000) or --num-envs (now 1), or checkpoint "
                                         "without the replay buffer (--set checkpoint_replay=false"),
              std::string::npos)
        << e.what();
  }
  config.checkpoint_replay = false;
  const MemoryEstimate without = estimate_run_memory(config, spec);
  EXPECT_EQ(without.checkpoint, 0U);
  EXPECT_EQ(without.describe("replay buffer").find("checkpoint"), std::string::npos);
  EXPECT_NO_THROW(check_run_memory(config, spec, 16000000000ULL));
}

// Rank 0 of a world holds every other rank's state while it writes a checkpoint (each a replay buffer here):
// (W + 2) buffers at its peak; the ranks of one machine share its memory, rank 0 among them or not.
TEST(RunMemory, RankZeroCountsEveryRanksStateAndAMachineItsRanks) {
  TrainConfig config = million_slot_dqn();
  const envs::EnvSpec spec = stacked_pixels();
  const MemoryEstimate alone = estimate_run_memory(config, spec);
  EXPECT_EQ(alone.gathered, 0U);
  const MemoryEstimate rank0 = estimate_run_memory(config, spec, 4);
  EXPECT_EQ(rank0.gathered, 3 * (alone.buffer + alone.network));
  EXPECT_NE(rank0.describe("replay buffer").find(" + other ranks' states 21.4 GB = "), std::string::npos)
      << rank0.describe("replay buffer");
  EXPECT_EQ(machine_memory(config, spec, MachineShare{4, 4, true}), rank0.total() + 3 * alone.total());
  EXPECT_EQ(machine_memory(config, spec, MachineShare{4, 2, false}), 2 * alone.total());  // another node's ranks
  EXPECT_EQ(machine_memory(config, spec, MachineShare{}), alone.total());
  // Each rank fits 32 GB, but rank 0's checkpoint of a world of 4 does not: refused, naming the world.
  EXPECT_NO_THROW(check_run_memory(config, spec, 32000000000ULL, MachineShare{4, 1, false}));
  try {
    check_run_memory(config, spec, 32000000000ULL, MachineShare{4, 1, true});
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("lower the world size (now 4)"), std::string::npos) << e.what();
  }
  config.checkpoint_replay = false;  // then a rank's state is its network only
  EXPECT_EQ(estimate_run_memory(config, spec, 4).gathered, 3 * alone.network);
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

TEST(RunMemory, AHugeReplayBufferSaturatesInsteadOfWrappingToASmallEstimate) {
  TrainConfig config;
  config.algo = "dqn";
  config.dqn.buffer_size = 737869762948382065;  // x (4 floats + 9 bytes) wraps round to 2^64 + 21
  envs::EnvSpec spec;
  spec.obs_shape = {4};
  spec.num_actions = 2;
  const MemoryEstimate estimate = estimate_run_memory(config, spec);
  EXPECT_EQ(estimate.buffer, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(estimate.total(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_THROW(check_run_memory(config, spec, 1ULL << 40), UsageError);
}

TEST(RunMemory, TheRecurrentCoreAndTheNoveltyNetworksAreCounted) {
  TrainConfig config;
  config.algo = "ppo";
  config.ac.trunk_fc = 8192;
  envs::EnvSpec spec;
  spec.obs_shape = {4};
  spec.num_actions = 2;
  const std::uint64_t memoryless = estimate_run_memory(config, spec).network;
  config.ac.gru = 2048;
  // 3 gates x (8192 inputs + 2048 recurrent + 2 biases) x 2048 units, 40 bytes each (measured peak RSS on
  // CartPole: 2.70 GB in all, where the estimate said 234 MB without the GRU).
  const std::uint64_t gru = 3ULL * (8192 * 2048 + 2048 * 2048 + 2 * 2048);
  // The three heads read the GRU's 2048 units instead of the trunk's 8192.
  const std::uint64_t heads_saved = 16ULL * 3 * (8192 - 2048) * static_cast<std::uint64_t>(config.ac.hidden);
  EXPECT_EQ(estimate_run_memory(config, spec).network, memoryless - heads_saved + 40 * gru);
  EXPECT_GT(estimate_run_memory(config, spec).total(), 2400000000ULL);
  const std::uint64_t recurrent = estimate_run_memory(config, spec).network;
  config.ac.novelty = 0.1;
  EXPECT_GT(estimate_run_memory(config, spec).network, recurrent);
  try {
    check_run_memory(config, spec, 1ULL << 30);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("ac.gru"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ivrl::agents
