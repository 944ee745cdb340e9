#include "envs/vector_env.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "envs/cartpole.h"
#include "envs/registry.h"

namespace ivrl::envs {
namespace {

// A pixel env whose observation spells out its state: byte 0 = steps in the episode, byte 1 = low byte of
// the episode seed, byte 2 = the last action. Episodes end by termination after `length` steps, or by
// truncation when `truncate` is set.
class ScriptedEnv final : public Env {
 public:
  ScriptedEnv(int length, bool truncate) : length_(length), truncate_(truncate) {
    spec_.name = "scripted";
    spec_.obs_type = ObsType::kPixels;
    spec_.obs_shape = {1, 1, 3};
    spec_.num_actions = 3;
    spec_.utilities = {{"u0", 1.F, ""}, {"u1", 1.F, ""}};
  }
  const EnvSpec& spec() const override { return spec_; }
  void reset(std::uint64_t seed, ObsSlot obs) override {
    seed_ = seed;
    steps_ = 0;
    write(obs, 0);
  }
  StepResult step(int action, ObsSlot obs) override {
    ++steps_;
    StepResult result;
    result.reward = static_cast<float>(action);
    result.utilities[0] = static_cast<float>(steps_);
    result.utilities[1] = -static_cast<float>(action);
    const bool end = steps_ == length_;
    result.terminated = end && !truncate_;
    result.truncated = end && truncate_;
    if (end) {
      result.episode.score = 100 + steps_;
      result.episode.length_steps = steps_;
    }
    write(obs, action);
    return result;
  }

 private:
  void write(ObsSlot obs, int action) const {
    obs[0] = static_cast<std::uint8_t>(steps_);
    obs[1] = static_cast<std::uint8_t>(seed_ & 0xFFU);
    obs[2] = static_cast<std::uint8_t>(action);
  }
  EnvSpec spec_;
  int length_;
  bool truncate_;
  std::uint64_t seed_ = 0;
  int steps_ = 0;
};

EnvFactory scripted(int length, bool truncate = false) {
  return [=](int) { return std::make_unique<ScriptedEnv>(length, truncate); };
}
EnvFactory cartpoles() {
  return [](int) { return std::make_unique<CartPole>(); };
}

TEST(VectorEnv, AutoResetKeepsFinalObservationAndEpisode) {
  VectorEnv env(scripted(3), VectorEnvOptions{2, 1, 99});
  std::vector<std::uint8_t> batch(env.batch_bytes());
  ASSERT_EQ(batch.size(), 6U);
  env.reset(batch);
  EXPECT_EQ(batch[0], 0);
  EXPECT_EQ(batch[1], episode_seed(99, 0, 0) & 0xFFU);
  EXPECT_EQ(batch[4], episode_seed(99, 1, 0) & 0xFFU);
  const std::vector<int> actions = {2, 1};
  env.step(actions, batch);
  env.step(actions, batch);
  EXPECT_FALSE(env.done(0));
  EXPECT_EQ(batch[0], 2);
  env.step(actions, batch);  // third step ends both episodes
  ASSERT_TRUE(env.done(0));
  ASSERT_TRUE(env.done(1));
  EXPECT_EQ(env.terminated()[0], 1);
  EXPECT_EQ(env.truncated()[0], 0);
  // The batch already holds the next episode's first observation, with the next episode seed...
  EXPECT_EQ(batch[0], 0);
  EXPECT_EQ(batch[1], episode_seed(99, 0, 1) & 0xFFU);
  // ...while the finished episode's last observation and stats stay available.
  const Span<const std::uint8_t> final0 = env.final_observation(0);
  EXPECT_EQ(final0[0], 3);
  EXPECT_EQ(final0[1], episode_seed(99, 0, 0) & 0xFFU);
  EXPECT_EQ(final0[2], 2);
  EXPECT_EQ(env.final_observation(1)[2], 1);
  EXPECT_DOUBLE_EQ(env.episode(0).score, 103.0);
  EXPECT_EQ(env.episode(1).length_steps, 3);
  EXPECT_EQ(env.episodes_started(0), 2);
  // Rewards and utilities of the final step are those of the finished episode.
  EXPECT_FLOAT_EQ(env.rewards()[0], 2.F);
  EXPECT_FLOAT_EQ(env.utilities()[0], 3.F);
  EXPECT_FLOAT_EQ(env.utilities()[1], -2.F);
  EXPECT_FLOAT_EQ(env.utilities()[3], -1.F);
  env.step(actions, batch);
  EXPECT_FALSE(env.done(0));
  EXPECT_EQ(batch[0], 1);
}

TEST(VectorEnv, TruncationIsReportedSeparately) {
  VectorEnv env(scripted(2, true), VectorEnvOptions{1, 1, 0});
  std::vector<std::uint8_t> batch(env.batch_bytes());
  env.reset(batch);
  const std::vector<int> actions = {0};
  env.step(actions, batch);
  env.step(actions, batch);
  EXPECT_EQ(env.truncated()[0], 1);
  EXPECT_EQ(env.terminated()[0], 0);
  EXPECT_TRUE(env.done(0));
}

// FNV-1a over every observation byte, reward, utility and done flag of a random-action run.
std::uint64_t trajectory_hash(int num_envs, int threads, int steps, std::uint64_t seed, bool adaptive = true,
                              int* probes = nullptr) {
  VectorEnvOptions options{num_envs, threads, seed};
  options.adaptive_fan_out = adaptive;
  VectorEnv env(cartpoles(), options);
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<int> actions(static_cast<std::size_t>(num_envs));
  Rng rng(seed + 1);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  auto absorb = [&](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ULL;
  };
  env.reset(batch);
  absorb(batch.data(), batch.size());
  for (int t = 0; t < steps; ++t) {
    for (int& action : actions) action = static_cast<int>(rng.below(2));
    env.step(actions, batch);
    absorb(batch.data(), batch.size());
    absorb(env.rewards().data(), env.rewards().size() * sizeof(float));
    absorb(env.utilities().data(), env.utilities().size() * sizeof(float));
    absorb(env.terminated().data(), env.terminated().size());
    absorb(env.truncated().data(), env.truncated().size());
    for (int i = 0; i < num_envs; ++i) {
      if (env.done(i)) absorb(env.final_observation(i).data(), env.final_observation(i).size());
    }
  }
  if (probes != nullptr) *probes = env.fan_out_choice().probes();
  return hash;
}

TEST(VectorEnv, TrajectoriesDoNotDependOnTheThreadCount) {
  const std::uint64_t one = trajectory_hash(64, 1, 300, 5);
  EXPECT_EQ(trajectory_hash(64, 2, 300, 5), one);
  EXPECT_EQ(trajectory_hash(64, 4, 300, 5), one);
  EXPECT_EQ(trajectory_hash(7, 3, 300, 5), trajectory_hash(7, 1, 300, 5));
  EXPECT_NE(trajectory_hash(64, 1, 300, 6), one);
}

TEST(VectorEnv, SteppingInlineOrOnThePoolGivesTheSameTrajectories) {
  // 3000 steps: the choice probes the other way several times (and may switch); nothing it does shows.
  int probes = 0;
  const std::uint64_t adaptive = trajectory_hash(16, 2, 3000, 9, true, &probes);
  EXPECT_GE(probes, 2);
  EXPECT_EQ(adaptive, trajectory_hash(16, 2, 3000, 9, false));
  EXPECT_EQ(adaptive, trajectory_hash(16, 1, 3000, 9));
}

TEST(VectorEnv, CartPoleTrajectoryIsGolden) {
  // Locks the seeding scheme, the RNG and the physics: a change to any of them changes this hash.
  EXPECT_EQ(trajectory_hash(8, 1, 1000, 42), 0x72a62032d6f4e719ULL);
}

TEST(VectorEnv, ManyEpisodesFinishUnderRandomActions) {
  VectorEnv env(cartpoles(), VectorEnvOptions{16, 2, 3});
  std::vector<std::uint8_t> batch(env.batch_bytes());
  std::vector<int> actions(16, 0);
  Rng rng(0);
  env.reset(batch);
  int finished = 0;
  double total_length = 0;
  for (int t = 0; t < 2000; ++t) {
    for (int& action : actions) action = static_cast<int>(rng.below(2));
    env.step(actions, batch);
    for (int i = 0; i < 16; ++i) {
      if (env.done(i)) {
        ++finished;
        total_length += env.episode(i).length_steps;
        EXPECT_DOUBLE_EQ(env.episode(i).score, env.episode(i).length_steps);
      }
    }
  }
  // A uniformly random CartPole policy lasts about 22 steps on average.
  EXPECT_GT(finished, 1000);
  EXPECT_NEAR(total_length / finished, 22.0, 3.0);
}

TEST(VectorEnv, RejectsBadActionsAndBuffers) {
  VectorEnv env(cartpoles(), VectorEnvOptions{2, 1, 0});
  std::vector<std::uint8_t> batch(env.batch_bytes());
  env.reset(batch);
  EXPECT_THROW(env.step(std::vector<int>{0, 2}, batch), EnvError);
  EXPECT_THROW(env.step(std::vector<int>{-1, 0}, batch), EnvError);
  EXPECT_THROW(env.step(std::vector<int>{0}, batch), std::invalid_argument);
  std::vector<std::uint8_t> small(env.batch_bytes() - 1);
  EXPECT_THROW(env.reset(small), std::invalid_argument);
}

TEST(VectorEnv, RejectsBadSizes) {
  EXPECT_THROW(VectorEnv(cartpoles(), VectorEnvOptions{0, 1, 0}), EnvError);
  EXPECT_THROW(VectorEnv(cartpoles(), VectorEnvOptions{2, 3, 0}), EnvError);
}

}  // namespace
}  // namespace ivrl::envs

namespace ivrl::envs {
namespace {

// Steps `env` `steps` times with actions drawn from `rng`.
void random_steps(VectorEnv& env, std::vector<std::uint8_t>& batch, Rng& rng, int steps) {
  std::vector<int> actions(static_cast<std::size_t>(env.num_envs()));
  for (int s = 0; s < steps; ++s) {
    for (int& a : actions) a = static_cast<int>(rng.below(static_cast<std::uint32_t>(env.spec().num_actions)));
    env.step(actions, batch);
  }
}

TEST(VectorEnv, RestoreReplaysEachEnvsEpisodeToTheSameStateBitForBit) {
  for (const char* name : {"cartpole", "defend_the_center"}) {
    EnvConfig config;
    config.name = name;
    const VectorEnvOptions options{3, 1, 42, /*record_actions=*/true};
    VectorEnv original(make_env_factory(config), options);
    std::vector<std::uint8_t> batch(original.batch_bytes());
    original.reset(batch);
    Rng rng(5);
    random_steps(original, batch, rng, 137);  // episodes end and restart along the way
    const std::vector<EnvEpisodeState> states = original.episode_states();
    ASSERT_EQ(states.size(), 3U);
    EXPECT_GT(states[0].episodes_started, 0);

    VectorEnv restored(make_env_factory(config), options);
    std::vector<std::uint8_t> restored_batch(restored.batch_bytes());
    restored.restore(states, restored_batch);
    EXPECT_EQ(restored_batch, batch) << name;
    // From here both go on identically, episode ends included.
    Rng a(9);
    Rng b(9);
    random_steps(original, batch, a, 211);
    random_steps(restored, restored_batch, b, 211);
    EXPECT_EQ(restored_batch, batch) << name;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(restored.episodes_started(i), original.episodes_started(i)) << name;
  }
}

TEST(VectorEnv, RestoreRejectsStatesThatDoNotFit) {
  const VectorEnvOptions options{2, 1, 1, /*record_actions=*/true};
  VectorEnv env(scripted(3), options);
  std::vector<std::uint8_t> batch(env.batch_bytes());
  EXPECT_THROW(env.restore({EnvEpisodeState{1, {}}}, batch), EnvError);  // 1 state, 2 envs
  EXPECT_THROW(env.restore({EnvEpisodeState{1, {0, 1, 2}}, EnvEpisodeState{1, {}}}, batch), EnvError);  // ends early
  EXPECT_THROW(env.restore({EnvEpisodeState{0, {}}, EnvEpisodeState{1, {}}}, batch), EnvError);
  VectorEnv plain(scripted(3), VectorEnvOptions{2, 1, 1});
  EXPECT_THROW(plain.episode_states(), std::logic_error);
}

}  // namespace
}  // namespace ivrl::envs
