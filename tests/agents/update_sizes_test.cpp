// The sizes an update draws from are checked before a run starts: a replay window, a batch or a minibatch
// that the run cannot fill is one line naming the key, where it was set and the fix.

#include "agents/update_sizes.h"

#include <gtest/gtest.h>

#include <string>

#include "agents/train_config.h"
#include "tests/agents/config_error.h"

namespace ivrl::agents {
namespace {

std::string sizes_error(const std::string& algo, const std::string& yaml) {
  return config_error(algo, yaml, check_update_sizes);
}

TEST(UpdateSizes, EveryEnvsReplayRingHoldsOneNStepSampleWithItsFrameStack) {
  // n_step 100 in 16 slots crashed a run once learning started ("too few sampleable transitions").
  EXPECT_EQ(sizes_error("dqn", "dqn:\n  n_step: 100\n  buffer_size: 16\n  learning_starts: 100\n"),
            "user.yaml:3: dqn.buffer_size is 16, so each of the 1 envs keeps 16 transitions, fewer than one 100-step "
            "sample with its 1-frame stack needs (101); set dqn.buffer_size to at least 101 (or a smaller dqn.n_step)");
  // The ring is per env, and pixel frames stack: 3-step returns with 4 frames need 7 slots in each of 8 envs.
  const std::string pixels = "env:\n  frames:\n    enabled: true\n    stack: 4\n";
  EXPECT_NE(
      sizes_error("dqn", "num_envs: 8\n" + pixels + "dqn:\n  n_step: 3\n  buffer_size: 48\n  learning_starts: 24\n")
          .find("each of the 8 envs keeps 6 transitions, fewer than one 3-step sample with its 4-frame stack "
                "needs (7)"),
      std::string::npos);
  EXPECT_EQ(
      sizes_error("dqn", "num_envs: 8\n" + pixels + "dqn:\n  n_step: 3\n  buffer_size: 56\n  learning_starts: 24\n"),
      "");
}

TEST(UpdateSizes, ABatchNoLargerThanTheBufferAndLearningOnlyOnceAnNStepWindowExists) {
  EXPECT_EQ(sizes_error("double-dqn", "dqn:\n  batch_size: 1000\n  buffer_size: 100\n  learning_starts: 50\n"),
            "user.yaml:2: dqn.batch_size is 1000 but the replay buffer holds 100; a batch would draw the same "
            "transitions many times, so set dqn.batch_size to at most 100 (or raise dqn.buffer_size)");
  // 4 envs, 3-step returns: the first update follows the vector step at or past learning_starts, and each env
  // needs 3 steps: 8 agent steps (2 vector steps) are too few, 9 (3) enough.
  EXPECT_EQ(sizes_error("iv-dqn", "num_envs: 4\ndqn:\n  n_step: 3\n  learning_starts: 8\n"),
            "user.yaml:4: dqn.learning_starts is 8, but the first update would come after 2 steps of each env, "
            "before any 3-step return exists (dqn.n_step, num_envs 4); set dqn.learning_starts to at least 9");
  EXPECT_EQ(sizes_error("iv-dqn", "num_envs: 4\ndqn:\n  n_step: 3\n  learning_starts: 9\n"), "");
  // 1-step returns can start at once (the first update follows the first step).
  EXPECT_EQ(sizes_error("dqn", "dqn:\n  learning_starts: 0\n"), "");
  // The largest learning_starts is far past any window (its rounding up overflowed to a negative count).
  EXPECT_EQ(sizes_error("dqn", "num_envs: 2\ndqn:\n  n_step: 3\n  learning_starts: 9223372036854775807\n"), "");
}

TEST(UpdateSizes, MinibatchesAndUpdateChunksAreNoMoreThanTheSamplesOrSequencesTheySplit) {
  // 2 envs x 5 steps = 10 samples: 11 minibatches cannot be filled; a PPO minibatch of 2 splits in 2 chunks.
  EXPECT_EQ(sizes_error("ppo", "num_envs: 2\nac:\n  n_steps: 5\n  minibatches: 11\n"),
            "user.yaml:4: ac.minibatches is 11 but a rollout holds only 10 samples (ac.n_steps x num_envs); set "
            "ac.minibatches to at most 10 (or a longer rollout)");
  EXPECT_EQ(sizes_error("ppo", "num_envs: 2\nac:\n  n_steps: 5\n  minibatches: 5\n  update_chunks: 3\n"),
            "user.yaml:5: ac.update_chunks is 3 but a gradient step has only 2 samples to split; set "
            "ac.update_chunks to at most 2");
  EXPECT_EQ(sizes_error("ppo", "num_envs: 2\nac:\n  n_steps: 5\n  minibatches: 5\n  update_chunks: 2\n"), "");
  // A2C's one step splits the whole rollout; a recurrent one splits env sequences.
  EXPECT_EQ(sizes_error("a2c", "num_envs: 2\nac:\n  n_steps: 5\n  update_chunks: 10\n"), "");
  EXPECT_NE(sizes_error("iv-a2c", "num_envs: 2\nac:\n  gru: 8\n  update_chunks: 3\n")
                .find("ac.update_chunks is 3 but a gradient step has only 2 env sequences to split"),
            std::string::npos);
}

TEST(UpdateSizes, UpdateChunksAreCheckedAgainstTheLargestOfUnevenMinibatches) {
  // 6 envs in 4 recurrent minibatches: 1, 2, 1, 2 sequences; 2 chunks still split the larger ones.
  EXPECT_EQ(sizes_error("ppo", "num_envs: 6\nac:\n  gru: 8\n  minibatches: 4\n  update_chunks: 2\n"), "");
  EXPECT_NE(sizes_error("ppo", "num_envs: 6\nac:\n  gru: 8\n  minibatches: 4\n  update_chunks: 3\n")
                .find("a gradient step has only 2 env sequences to split"),
            std::string::npos);
}

TEST(UpdateSizes, NoMoreEnvThreadsThanEnvs) {
  EXPECT_EQ(sizes_error("ppo", "num_envs: 1\nenv_threads: 2\n"),
            "user.yaml:2: env_threads is 2 but num_envs is 1; use at most one thread per env");
  EXPECT_EQ(sizes_error("dqn", "num_envs: 2\nenv_threads: 2\n"), "");
}

}  // namespace
}  // namespace ivrl::agents
