// GameEnv: action space, rewards and utilities per agent step, frame skip, determinism.

#include "envs/game/game_env.h"

#include <gtest/gtest.h>

#include "envs/registry.h"
#include "envs/vector_env.h"
#include "tests/envs/game/scenario_fixture.h"

namespace ivrl::envs::game {
namespace {

std::unique_ptr<GameEnv> make(const std::shared_ptr<const Scenario>& scenario, GameEnvConfig config = {}) {
  return std::make_unique<GameEnv>(scenario, make_assets(), config);
}

struct Frame {
  std::vector<std::uint8_t> bytes;
  explicit Frame(const EnvSpec& spec) : bytes(spec.obs_bytes()) {}
  ObsSlot slot() { return ObsSlot(bytes.data(), bytes.size()); }
};

TEST(GameEnv, SpecFollowsTheScenarioAndConfig) {
  EnvConfig config;
  config.name = "defend_the_line";
  config.game.format = "rgb";
  config.game.width = 84;
  config.game.height = 64;
  const auto env = make_env_factory(config)(0);
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.obs_type, ObsType::kPixels);
  EXPECT_EQ(spec.obs_shape, (std::vector<int>{3, 64, 84}));
  EXPECT_EQ(spec.num_actions, 32);
  EXPECT_EQ(spec.buttons.front(), "MOVE_LEFT");
  EXPECT_EQ(spec.action_names[1], "ATTACK");
  EXPECT_EQ(spec.action_names[16], "MOVE_LEFT");
  EXPECT_EQ(spec.action_names[31], "MOVE_LEFT+MOVE_RIGHT+TURN_LEFT+TURN_RIGHT+ATTACK");
  EXPECT_EQ(spec.utility_names(), (std::vector<std::string>{"env_reward", "health", "ammo", "kills"}));
  EXPECT_FLOAT_EQ(spec.utilities[0].scale, 400.F);
  EXPECT_EQ(spec.frame_skip, 4);
}

TEST(GameEnv, ButtonsOverrideSpansTheirCombinations) {
  EnvConfig config;
  config.name = "defend_the_center";
  config.game.buttons = {"MOVE_LEFT",     "MOVE_RIGHT", "ATTACK",    "MOVE_FORWARD",
                         "MOVE_BACKWARD", "TURN_LEFT",  "TURN_RIGHT"};
  EXPECT_EQ(make_env_factory(config)(0)->spec().num_actions, 128);
}

TEST(GameEnv, KillGivesRewardAndUtilities) {
  auto env = make(testing::room("[{class: ZombieMan, position: [600, 0], health: 1, speed: 0}]"),
                  GameEnvConfig{160, 120, "gray", 5, {}, true});
  Frame frame(env->spec());
  env->reset(0, frame.slot());
  // Buttons [ATTACK, TURN_LEFT, ...]: ATTACK alone is the most significant bit of 7.
  const int attack = 1 << 6;
  const StepResult result = env->step(attack, frame.slot());
  EXPECT_FLOAT_EQ(result.reward, 1.F);
  EXPECT_FLOAT_EQ(result.utilities[0], 1.F / 400);
  EXPECT_FLOAT_EQ(result.utilities[1], 0.F);
  EXPECT_FLOAT_EQ(result.utilities[2], -1.F / 200);
  EXPECT_FLOAT_EQ(result.utilities[3], 1.F);
  EXPECT_FALSE(result.done());
  const StepResult idle = env->step(0, frame.slot());
  EXPECT_FLOAT_EQ(idle.reward, 0.F);
  EXPECT_FLOAT_EQ(idle.utilities[3], 0.F);
}

TEST(GameEnv, DeathGivesThePenaltyAndEpisodeStats) {
  auto env = make(testing::room("[{class: Demon, position: [100, 0], angle: 180}]"));
  Frame frame(env->spec());
  env->reset(3, frame.slot());
  StepResult result;
  int steps = 0;
  float health_total = 0;
  do {
    result = env->step(0, frame.slot());
    health_total += result.utilities[1];
    ++steps;
  } while (!result.done() && steps < 1000);
  EXPECT_TRUE(result.terminated);
  EXPECT_FALSE(result.truncated);
  EXPECT_FLOAT_EQ(result.reward, -1.F);
  EXPECT_FLOAT_EQ(result.utilities[0], -1.F / 400);
  EXPECT_NEAR(health_total, -1.0, 1e-5);  // all 100 health lost, /100
  EXPECT_TRUE(result.episode.died);
  EXPECT_FALSE(result.episode.goal);
  EXPECT_EQ(result.episode.final_health, 0.F);
  EXPECT_EQ(result.episode.health_lost, 100.F);
  EXPECT_EQ(result.episode.length_steps, steps);
  EXPECT_DOUBLE_EQ(result.episode.score, -1.0);
  EXPECT_EQ(result.episode.final_ammo, 50.F);
}

TEST(GameEnv, TimeoutTruncates) {
  auto env = make(testing::room("[]", 50, "episode_timeout: 20\n"), GameEnvConfig{160, 120, "gray", 4, {}, true});
  Frame frame(env->spec());
  env->reset(0, frame.slot());
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(env->step(0, frame.slot()).done());
  const StepResult last = env->step(0, frame.slot());
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_EQ(last.episode.length_tics, 20);
}

TEST(GameEnv, FrameSkipAdvancesThatManyTics) {
  auto env = make(testing::room(), GameEnvConfig{160, 120, "gray", 7, {}, true});
  Frame frame(env->spec());
  env->reset(0, frame.slot());
  env->step(0, frame.slot());
  EXPECT_EQ(env->game().tic(), 7);
}

// FNV-1a over the frames and game variables of a seeded random-action run.
std::uint64_t run_hash(const std::string& name, int threads, int envs) {
  EnvConfig config;
  config.name = name;
  VectorEnv vec(make_env_factory(config), VectorEnvOptions{envs, threads, 11});
  std::vector<std::uint8_t> batch(vec.batch_bytes());
  std::vector<int> actions(static_cast<std::size_t>(envs));
  Rng rng(5);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  auto absorb = [&](const void* data, std::size_t size) {
    const auto* b = static_cast<const std::uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ b[i]) * 0x100000001b3ULL;
  };
  vec.reset(batch);
  for (int t = 0; t < 300; ++t) {
    for (int& a : actions) a = static_cast<int>(rng.below(static_cast<std::uint32_t>(vec.spec().num_actions)));
    vec.step(actions, batch);
    absorb(batch.data(), batch.size());
    absorb(vec.utilities().data(), vec.utilities().size() * sizeof(float));
    absorb(vec.rewards().data(), vec.rewards().size() * sizeof(float));
  }
  return hash;
}

TEST(GameEnv, DeterministicWhateverTheThreadCount) {
  const std::uint64_t one = run_hash("defend_the_center", 1, 4);
  EXPECT_EQ(run_hash("defend_the_center", 2, 4), one);
  EXPECT_EQ(run_hash("defend_the_center", 4, 4), one);
  EXPECT_EQ(run_hash("defend_the_line", 2, 3), run_hash("defend_the_line", 1, 3));
  // Things that appear during the episode (spawners, random items) do not depend on threads either.
  for (const char* name : {"take_cover", "health_gathering_supreme", "arena"}) {
    EXPECT_EQ(run_hash(name, 2, 3), run_hash(name, 1, 3)) << name;
  }
}

TEST(GameEnv, GoldenHashes) {
  // Lock the simulation and the renderer: any change to either changes these.
  EXPECT_EQ(run_hash("defend_the_center", 1, 2), 1816372042533915114ULL);
  EXPECT_EQ(run_hash("defend_the_line", 1, 2), 17042028225218888038ULL);
  EXPECT_EQ(run_hash("deadly_corridor", 1, 2), 7796010354343589184ULL);
  EXPECT_EQ(run_hash("arena", 1, 2), 4701091130985290049ULL);
  EXPECT_EQ(run_hash("basic", 1, 2), 4173362367236057076ULL);
  EXPECT_EQ(run_hash("take_cover", 1, 2), 11434651026494848181ULL);
  EXPECT_EQ(run_hash("health_gathering", 1, 2), 15559456959235387624ULL);
  EXPECT_EQ(run_hash("health_gathering_supreme", 1, 2), 8289048088888272800ULL);
  EXPECT_EQ(run_hash("my_way_home", 1, 2), 18371622173938795453ULL);  // utilities included: env_reward unscaled
}

}  // namespace
}  // namespace ivrl::envs::game
