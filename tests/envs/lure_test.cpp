#include "envs/lure.h"

#include <gtest/gtest.h>

#include <vector>

#include "envs/registry.h"

namespace ivrl::envs {
namespace {

TEST(Lure, WorkPaysTheNativeRewardForTwentyStepsAndTheLureEndsTheEpisode) {
  Lure env;
  ASSERT_EQ(env.spec().num_utilities(), 2);
  EXPECT_EQ(env.spec().utility_names(), (std::vector<std::string>{"work", "lure"}));
  std::vector<std::uint8_t> buffer(env.spec().obs_bytes());
  const ObsSlot obs(buffer.data(), buffer.size());
  env.reset(0, obs);
  EXPECT_FLOAT_EQ(obs_values(obs)[0], 1.F);
  for (int t = 1; t <= 20; ++t) {
    const StepResult r = env.step(0, obs);
    EXPECT_FLOAT_EQ(r.reward, 1.F);
    EXPECT_FLOAT_EQ(r.utilities[0], 1.F);
    EXPECT_FLOAT_EQ(r.utilities[1], 0.F);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, t == 20);
    EXPECT_FLOAT_EQ(obs_values(obs)[0], (20.F - t) / 20.F);
    if (t == 20) {
      EXPECT_DOUBLE_EQ(r.episode.score, 20.0);
    }
  }
  env.reset(1, obs);
  env.step(0, obs);
  const StepResult lured = env.step(1, obs);
  EXPECT_FLOAT_EQ(lured.reward, 0.F);
  EXPECT_FLOAT_EQ(lured.utilities[1], 1.F);
  EXPECT_TRUE(lured.terminated);
  EXPECT_DOUBLE_EQ(lured.episode.score, 1.0);
  EXPECT_EQ(lured.episode.length_steps, 2);
}

TEST(Lure, IsBuiltInAndTakesNoScenarioSettings) {
  EnvConfig config;
  config.name = "lure";
  EXPECT_FALSE(is_scenario(config));
  EXPECT_EQ(make_env_factory(config)(0)->spec().name, "lure");
}

}  // namespace
}  // namespace ivrl::envs
