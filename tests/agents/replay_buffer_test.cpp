#include "agents/replay_buffer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <limits>
#include <set>
#include <string>

#include "agents/archive.h"
#include "agents/state_archive.h"
#include "core/error.h"

namespace ivrl::agents {
namespace {

// A 2-element vector observation encoding (episode, t): [100·episode + t, −(100·episode + t)].
torch::Tensor vec_obs(int episode, int t) {
  const float v = static_cast<float>(100 * episode + t);
  return torch::tensor({v, -v});
}

ReplayBufferOptions vector_options(std::int64_t capacity, int envs = 1) {
  ReplayBufferOptions options;
  options.capacity = capacity;
  options.num_envs = envs;
  options.num_actions = 100;
  options.frame_shape = {2};
  return options;
}

// 64 slots of gray frames of `frame_shape`, `stack` to an observation, 4 actions.
ReplayBufferOptions pixel_options(std::vector<std::int64_t> frame_shape, int stack) {
  ReplayBufferOptions options;
  options.capacity = 64;
  options.frame_shape = std::move(frame_shape);
  options.stack = stack;
  options.pixels = true;
  options.num_actions = 4;
  return options;
}

// Plays one episode of `length` steps into `buffer`: action t, reward t.
void play(ReplayBuffer& buffer, int env, int episode, int length, bool truncate) {
  buffer.start_episode(env, vec_obs(episode, 0));
  for (int t = 0; t < length; ++t) {
    const bool last = t + 1 == length;
    const torch::Tensor next = last ? vec_obs(episode, 90) : vec_obs(episode, t + 1);  // 90 marks the final obs
    buffer.add(env, t, static_cast<float>(t), last && !truncate, last && truncate, next);
  }
}

TEST(ReplayBuffer, OneStepSamplesPairEachObservationWithItsSuccessor) {
  ReplayBuffer buffer(vector_options(64));
  play(buffer, 0, 1, 5, false);
  EXPECT_EQ(buffer.size(), 5);
  Rng rng(0);
  const ReplayBatch batch = buffer.sample(200, 1, 0.9, rng);
  std::set<int> seen;
  for (int b = 0; b < 200; ++b) {
    const int t = static_cast<int>(batch.obs[b][0].item<float>()) - 100;
    seen.insert(t);
    EXPECT_EQ(batch.obs[b][1].item<float>(), -(100.F + t));
    EXPECT_EQ(batch.actions[b].item<std::int64_t>(), t);
    EXPECT_FLOAT_EQ(batch.returns[b].item<float>(), static_cast<float>(t));
    const bool last = t == 4;
    EXPECT_EQ(batch.next_obs[b][0].item<float>(), 100.F + (last ? 90 : t + 1));
    EXPECT_FLOAT_EQ(batch.discount[b].item<float>(), last ? 0.F : 0.9F);  // termination: no bootstrap
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3, 4}));
}

TEST(ReplayBuffer, TruncationBootstrapsFromTheFinalObservation) {
  ReplayBuffer buffer(vector_options(64));
  play(buffer, 0, 1, 3, true);
  Rng rng(1);
  const ReplayBatch batch = buffer.sample(100, 1, 0.5, rng);
  for (int b = 0; b < 100; ++b) {
    if (batch.obs[b][0].item<float>() != 102.F) continue;
    EXPECT_EQ(batch.next_obs[b][0].item<float>(), 190.F);
    EXPECT_FLOAT_EQ(batch.discount[b].item<float>(), 0.5F);
  }
}

TEST(ReplayBuffer, NStepReturnsStopAtEpisodeEnds) {
  ReplayBuffer buffer(vector_options(64));
  play(buffer, 0, 1, 5, false);
  play(buffer, 0, 2, 4, false);
  Rng rng(2);
  const ReplayBatch batch = buffer.sample(300, 3, 0.5, rng);
  for (int b = 0; b < 300; ++b) {
    const int code = static_cast<int>(batch.obs[b][0].item<float>());
    const int episode = code / 100;
    const int t = code % 100;
    const int length = episode == 1 ? 5 : 4;
    const int steps = std::min(3, length - t);
    float expected = 0;
    for (int i = 0; i < steps; ++i) expected += static_cast<float>(std::pow(0.5, i) * (t + i));
    EXPECT_FLOAT_EQ(batch.returns[b].item<float>(), expected) << code;
    const bool ended = t + steps == length;
    EXPECT_FLOAT_EQ(batch.discount[b].item<float>(), ended ? 0.F : 0.125F) << code;
    EXPECT_EQ(batch.next_obs[b][0].item<float>(), static_cast<float>(100 * episode + (ended ? 90 : t + 3))) << code;
  }
}

// An n-step window that ends in truncation: episode of 4 steps (rewards 0..3) cut by a time limit, n = 3,
// γ = 0.5. A window reaching the cut stops there but still bootstraps, from the final observation (190).
TEST(ReplayBuffer, AnNStepWindowEndingInTruncationBootstrapsFromTheFinalObservation) {
  ReplayBuffer buffer(vector_options(64));
  play(buffer, 0, 1, 4, true);
  Rng rng(3);
  const ReplayBatch batch = buffer.sample(300, 3, 0.5, rng);
  std::set<int> seen;
  for (int b = 0; b < 300; ++b) {
    const int t = static_cast<int>(batch.obs[b][0].item<float>()) - 100;
    seen.insert(t);
    const float expected_return[4] = {0 + 0.5F * 1 + 0.25F * 2, 1 + 0.5F * 2 + 0.25F * 3, 2 + 0.5F * 3, 3};
    const float expected_discount[4] = {0.125F, 0.125F, 0.25F, 0.5F};
    const float expected_next[4] = {103, 190, 190, 190};
    EXPECT_FLOAT_EQ(batch.returns[b].item<float>(), expected_return[t]) << t;
    EXPECT_FLOAT_EQ(batch.discount[b].item<float>(), expected_discount[t]) << t;
    EXPECT_EQ(batch.next_obs[b][0].item<float>(), expected_next[t]) << t;
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3}));
}

TEST(ReplayBuffer, WrapAroundKeepsOnlyTheNewestWindow) {
  ReplayBuffer buffer(vector_options(8));
  play(buffer, 0, 1, 30, false);  // 31 frames into 8 slots
  Rng rng(3);
  const ReplayBatch batch = buffer.sample(100, 1, 0.9, rng);
  for (int b = 0; b < 100; ++b) {
    const int t = static_cast<int>(batch.obs[b][0].item<float>()) - 100;
    EXPECT_GE(t, 30 - 7);
    EXPECT_EQ(batch.actions[b].item<std::int64_t>(), t);
  }
  EXPECT_EQ(buffer.size(), 7);
}

TEST(ReplayBuffer, EnvsWriteSeparateRings) {
  ReplayBuffer buffer(vector_options(32, 2));
  buffer.start_episode(0, vec_obs(1, 0));
  buffer.start_episode(1, vec_obs(2, 0));
  for (int t = 0; t < 4; ++t) {
    for (int env = 0; env < 2; ++env) {
      buffer.add(env, t, 0.F, false, false, vec_obs(env + 1, t + 1));
    }
  }
  Rng rng(4);
  const ReplayBatch batch = buffer.sample(100, 1, 0.9, rng);
  for (int b = 0; b < 100; ++b) {
    const float obs = batch.obs[b][0].item<float>();
    EXPECT_EQ(batch.next_obs[b][0].item<float>(), obs + 1);  // never crosses into the other env's ring
  }
}

TEST(ReplayBuffer, PixelStacksAreRebuiltFromSingleFramesAndClampedAtEpisodeStarts) {
  ReplayBuffer buffer(pixel_options({1, 2, 2}, 3));
  // Observation at step t of the episode holds frames (t−2, t−1, t), each filled with 10·episode + t.
  auto stacked = [](int episode, int t) {
    torch::Tensor obs = torch::empty({3, 2, 2}, torch::kUInt8);
    for (int j = 0; j < 3; ++j) obs[j].fill_(10 * episode + std::max(0, t - 2 + j));
    return obs;
  };
  for (int episode = 1; episode <= 2; ++episode) {
    buffer.start_episode(0, stacked(episode, 0));
    for (int t = 0; t < 4; ++t) {
      buffer.add(0, t, 0.F, t == 3, false, stacked(episode, t + 1));
    }
  }
  Rng rng(5);
  const ReplayBatch batch = buffer.sample(200, 1, 0.9, rng);
  ASSERT_EQ(batch.obs.sizes(), torch::IntArrayRef({200, 3, 2, 2}));
  for (int b = 0; b < 200; ++b) {
    const int newest = batch.obs[b][2][0][0].item<int>();
    const int episode = newest / 10;
    const int t = newest % 10;
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE((batch.obs[b][j] == 10 * episode + std::max(0, t - 2 + j)).all().item<bool>()) << newest;
      EXPECT_TRUE((batch.next_obs[b][j] == 10 * episode + std::max(0, t - 1 + j)).all().item<bool>()) << newest;
    }
  }
}

// A resume without the stored buffer starts mid-episode: the first transitions' stacks are the observation's
// own frames (1, 2, 3, 4 here), not its newest frame four times.
TEST(ReplayBuffer, AResumedEpisodeKeepsEveryFrameOfItsStack) {
  ReplayBuffer buffer(pixel_options({1, 1, 1}, 4));
  const auto stacked = [](int newest) {  // frames newest−3 .. newest
    torch::Tensor obs = torch::empty({4, 1, 1}, torch::kUInt8);
    for (int j = 0; j < 4; ++j) obs[j].fill_(newest - 3 + j);
    return obs;
  };
  buffer.resume_episode(0, stacked(4));
  EXPECT_EQ(buffer.size(), 0);  // the earlier frames are no transitions
  buffer.add(0, 1, 0.F, false, false, stacked(5));
  buffer.add(0, 2, 0.F, true, false, stacked(6));
  EXPECT_EQ(buffer.size(), 2);
  Rng rng(3);
  const ReplayBatch batch = buffer.sample(50, 1, 0.9, rng);
  for (int b = 0; b < 50; ++b) {
    const int newest = batch.obs[b][3][0][0].item<int>();
    ASSERT_TRUE(newest == 4 || newest == 5) << newest;
    EXPECT_EQ(batch.actions[b].item<std::int64_t>(), newest - 3);
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(batch.obs[b][j][0][0].item<int>(), newest - 3 + j);
      EXPECT_EQ(batch.next_obs[b][j][0][0].item<int>(), newest - 2 + j);
    }
  }
}

TEST(ReplayBuffer, AMillionAtariTransitionsFitInSevenPointOneGigabytes) {
  ReplayBufferOptions options;
  options.capacity = 16;
  options.frame_shape = {1, 84, 84};
  options.stack = 4;
  options.pixels = true;
  const ReplayBuffer buffer(options);
  EXPECT_LE(buffer.bytes_per_slot() * 1000000, 7100000000LL);
  EXPECT_EQ(buffer.bytes_per_slot(), 84 * 84 + 4 + 4 + 1);  // frame, action, reward, flags
}

TEST(ReplayBuffer, SamplingTooEarlyIsAnError) {
  ReplayBuffer buffer(vector_options(16));
  buffer.start_episode(0, vec_obs(1, 0));
  Rng rng(6);
  EXPECT_THROW(buffer.sample(4, 1, 0.9, rng), Error);
}

// A checkpoint holds the slots written so far: a buffer of 1000 slots with 12 written saves 12 frames, and
// a fresh buffer that loads them samples exactly what the original does.
TEST(ReplayBuffer, SavesOnlyWrittenSlotsAndLoadsThemBack) {
  ReplayBuffer buffer(vector_options(1000, 2));
  play(buffer, 0, 1, 5, false);
  play(buffer, 1, 2, 4, true);
  Archive archive;
  buffer.save(archive);
  const std::string bytes = archive.to_bytes();
  EXPECT_LT(bytes.size(), 20000U);  // the whole buffer would be 1000 slots x 4 tensors
  const Archive in = Archive::from_bytes(bytes);
  EXPECT_EQ(in.tensor("env0/frames").size(0), 6);  // 5 steps + the final observation
  ReplayBuffer restored(vector_options(1000, 2));
  restored.load(in);
  EXPECT_EQ(restored.size(), buffer.size());
  Rng a(7);
  Rng b(7);
  const ReplayBatch x = buffer.sample(16, 2, 0.9, a);
  const ReplayBatch y = restored.sample(16, 2, 0.9, b);
  EXPECT_TRUE(torch::equal(x.obs, y.obs));
  EXPECT_TRUE(torch::equal(x.next_obs, y.next_obs));
  EXPECT_TRUE(torch::equal(x.returns, y.returns));
  EXPECT_TRUE(torch::equal(x.discount, y.discount));
}

// A checkpoint's buffer with one field replaced: what a damaged or crafted state.pt holds.
Archive with_field(const Archive& saved, const std::string& key, const torch::Tensor& value) {
  Archive out;
  for (const char* name : {"head", "written", "env0/frames", "env0/actions", "env0/rewards", "env0/flags"}) {
    put_tensor(out, name, name == key ? value : saved.tensor(name));
  }
  return out;
}

std::string load_error(const Archive& archive) {
  ReplayBuffer buffer(vector_options(1000));
  try {
    buffer.load(archive);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "no error";
}

// Values no run writes are refused at load, before they can index a network's output (an action past the
// last: an out-of-bounds gather), overflow a position, or poison the targets.
TEST(ReplayBuffer, ACheckpointWithValuesNoRunWritesIsRefused) {
  ReplayBuffer buffer(vector_options(1000));
  play(buffer, 0, 1, 5, false);
  Archive saved;
  buffer.save(saved);
  ASSERT_EQ(load_error(saved), "no error");
  const auto ints = [](std::vector<int> v) { return torch::tensor(v, torch::kInt32); };
  EXPECT_EQ(load_error(with_field(saved, "env0/actions", ints({0, 1, 100, 3, 4, 0}))),
            "the replay buffer's env 0 holds action 100 where this run has actions 0 to 99");
  EXPECT_EQ(load_error(with_field(saved, "env0/actions", ints({0, -1, 2, 3, 4, 0}))),
            "the replay buffer's env 0 holds action -1 where this run has actions 0 to 99");
  torch::Tensor rewards = saved.tensor("env0/rewards").clone();
  rewards[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(load_error(with_field(saved, "env0/rewards", rewards)),
            "the replay buffer's env 0 holds a reward that is not finite");
  torch::Tensor flags = saved.tensor("env0/flags").clone();
  flags[1] = 16;
  EXPECT_EQ(load_error(with_field(saved, "env0/flags", flags)),
            "the replay buffer's env 0 holds flags that no run writes");
  Archive unstarted;  // an env that never wrote its episode's first frame: the next add would have no slot
  put_tensor(unstarted, "head", torch::tensor({std::int64_t{-1}}, torch::kInt64));
  put_tensor(unstarted, "written", torch::tensor({std::int64_t{0}}, torch::kInt64));
  EXPECT_NE(load_error(unstarted).find("has 0 frames written"), std::string::npos) << load_error(unstarted);
  const std::int64_t huge = std::numeric_limits<std::int64_t>::max();
  Archive overflow;
  put_tensor(overflow, "head", torch::tensor({huge - 1}, torch::kInt64));
  put_tensor(overflow, "written", torch::tensor({huge}, torch::kInt64));
  EXPECT_NE(load_error(overflow).find("has 9223372036854775807 frames written"), std::string::npos)
      << load_error(overflow);
}

}  // namespace
}  // namespace ivrl::agents
