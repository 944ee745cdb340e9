// The training config: the algorithm's switches follow from algo alone, and settings the run would ignore
// or that would change the algorithm behind the user's back are refused.

#include "agents/train_config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/agents/config_error.h"

namespace ivrl::agents {
namespace {

std::string settings_error(const std::string& algo, const std::string& yaml) {
  return config_error(algo, yaml, check_settings_apply);
}

// Issue 12, bug 4: a file carrying double_q, dueling or innate no longer trains another algorithm.
TEST(TrainConfig, ApplyAlgorithmSetsEverySwitchFromAlgoAlone) {
  TrainConfig config;
  config.dqn.double_q = config.dqn.dueling = config.dqn.innate = true;
  config.algo = "dqn";
  config.apply_algorithm();
  EXPECT_FALSE(config.dqn.double_q);
  EXPECT_FALSE(config.dqn.dueling);
  EXPECT_FALSE(config.dqn.innate);
  config.algo = "dueling-dqn";
  config.apply_algorithm();
  EXPECT_TRUE(config.dqn.dueling);
  EXPECT_FALSE(config.dqn.double_q);
  config.ac.innate = true;
  config.algo = "ppo";
  config.apply_algorithm();
  EXPECT_EQ(config.ac.method, "ppo");
  EXPECT_FALSE(config.ac.innate);
  config.algo = "iv-a2c";
  config.apply_algorithm();
  EXPECT_EQ(config.ac.method, "a2c");
  EXPECT_TRUE(config.ac.innate);
}

TEST(TrainConfig, SwitchesTheAlgoImpliesAreRefusedWhenTheUserSetsThem) {
  EXPECT_EQ(settings_error("dqn", "dqn:\n  innate: true\n"),
            "user.yaml:2: dqn.innate is set by --algo (it would silently train another algorithm); remove it and "
            "choose --algo iv-dqn instead");
  EXPECT_NE(settings_error("dqn", "dqn:\n  double_q: false\n").find("choose --algo double-dqn"), std::string::npos);
  EXPECT_NE(settings_error("a2c", "ac:\n  method: ppo\n").find("ac.method is set by --algo"), std::string::npos);
  EXPECT_EQ(settings_error("dqn", "dqn:\n  lr: 0.001\n"), "");
}

// dqn.trunk_fc and ac.update_chunks (issue 13): out of range or non-numeric is refused at load, naming the key.
TEST(TrainConfig, TrunkFcAndUpdateChunksOutOfRangeOrMalformedAreRefused) {
  struct Case {
    std::string section;
    std::string key;
    std::vector<std::string> values;
  };
  const std::vector<Case> cases = {{"dqn", "trunk_fc", {"-1", "65537", "wide", "''"}},
                                   {"ac", "update_chunks", {"0", "4097", "two", "''"}}};
  for (const auto& [section, key, values] : cases) {
    for (const std::string& value : values) {
      TrainConfig config;
      ConfigSchema schema;
      config.describe(schema);
      try {
        load_yaml_string(section + ":\n  " + key + ": " + value + "\n", "user.yaml", schema);
        ADD_FAILURE() << section << "." << key << ": " << value << " was accepted";
      } catch (const ConfigError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(key), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      }
    }
  }
}

TEST(TrainConfig, SettingsTheRunWouldIgnoreAreRefused) {
  EXPECT_NE(settings_error("ppo", "dqn:\n  lr: 0.1\n").find("user.yaml:2: dqn.lr is a DQN-family setting"),
            std::string::npos);
  EXPECT_NE(settings_error("iv-dqn", "ac:\n  lr: 0.1\n").find("ac.lr is an actor-critic setting"), std::string::npos);
  EXPECT_NE(settings_error("dqn", "env:\n  game:\n    frame_skip: 2\n").find("the env is cartpole"), std::string::npos);
  EXPECT_NE(settings_error("dqn", "env:\n  name: defend_the_center\n  cartpole:\n    max_steps: 10\n")
                .find("a CartPole setting, and the env is defend_the_center"),
            std::string::npos);
  EXPECT_EQ(settings_error("ppo", "env:\n  name: defend_the_center\n  game:\n    frame_skip: 2\n"), "");
}

// A setting of the run's own section that this configuration of it ignores is refused as well.
TEST(TrainConfig, SettingsTheirOwnSectionIgnoresHereAreRefused) {
  EXPECT_EQ(settings_error("iv-a2c", "ac:\n  epochs: 10\n"),
            "user.yaml:2: ac.epochs is a PPO setting, and --algo iv-a2c is A2C; it would be ignored, so remove it");
  EXPECT_EQ(settings_error("ppo", "ac:\n  epochs: 10\n  clip_range: 0.1\n"), "");
  EXPECT_NE(settings_error("ppo", "ac:\n  novelty_lr: 0.01\n")
                .find("ac.novelty_lr is the novelty predictor's, and "
                      "ac.novelty is 0 (no bonus)"),
            std::string::npos);
  EXPECT_EQ(settings_error("ppo", "ac:\n  novelty: 0.1\n  novelty_lr: 0.01\n"), "");
  EXPECT_NE(
      settings_error("ppo", "ac:\n  ent_coef: 0\n  anneal_ent_coef: true\n").find("annealing ac.ent_coef, which is 0"),
      std::string::npos);
  EXPECT_NE(settings_error("dqn", "dqn:\n  tau: 0.5\n").find("dqn.tau is the soft target update's, and it is hard"),
            std::string::npos);
  EXPECT_EQ(settings_error("dqn", "dqn:\n  target_update: soft\n  tau: 0.5\n"), "");
  EXPECT_NE(settings_error("dqn", "dqn:\n  target_update: soft\n  target_update_interval: 10\n").find("soft"),
            std::string::npos);
  EXPECT_NE(settings_error("dqn", "dqn:\n  epsilon_episodes: 50\n").find("dqn.epsilon_schedule is steps"),
            std::string::npos);
  EXPECT_NE(settings_error("dqn", "dqn:\n  epsilon_schedule: episodes\n  epsilon_fraction: 0.5\n")
                .find("dqn.epsilon_schedule is episodes"),
            std::string::npos);
  EXPECT_NE(settings_error("dqn", "dqn:\n  cnn: light\n").find("cartpole's observations are vectors"),
            std::string::npos);
  EXPECT_NE(settings_error("ppo", "env:\n  name: basic\nac:\n  mlp_hidden: [32]\n").find("observations are pixels"),
            std::string::npos);
  EXPECT_EQ(settings_error("ppo", "env:\n  name: basic\nac:\n  cnn: light\n"), "");
}

// Needs settings without a needs head, RMSprop's smoothing under Adam, a baseline's reward under an IV agent,
// fixed weights under the native reward, the replay's checkpoint without one, and periodic evaluations' size
// with none scheduled: each does nothing, so each is refused.
TEST(TrainConfig, SettingsOfAPartTheRunLacksAreRefused) {
  EXPECT_EQ(settings_error("a2c", "ac:\n  needs_lr: 0.01\n"),
            "user.yaml:2: ac.needs_lr is the needs head's, and --algo a2c has none (only IV-A2C and IV-PPO do); it "
            "would be ignored, so remove it");
  EXPECT_EQ(settings_error("iv-a2c", "ac:\n  needs_lr: 0.01\n  needs_coef: 2\n"), "");
  EXPECT_NE(settings_error("ppo", "ac:\n  optimizer: adam\n  rmsprop_alpha: 0.5\n")
                .find("RMSprop's, and ac.optimizer is adam"),
            std::string::npos);
  EXPECT_EQ(settings_error("a2c", "ac:\n  optimizer: rmsprop\n  rmsprop_alpha: 0.5\n"), "");
  EXPECT_NE(settings_error("iv-a2c", "ac:\n  reward: native\n").find("weighs the utilities by its needs"),
            std::string::npos);
  EXPECT_NE(settings_error("iv-dqn", "dqn:\n  fixed_weight: 3\n").find("weighs the utilities by its needs"),
            std::string::npos);
  EXPECT_NE(settings_error("dqn", "dqn:\n  reward: native\n  fixed_weight: 3\n").find("the reward is the native one"),
            std::string::npos);
  EXPECT_EQ(settings_error("a2c", "ac:\n  fixed_weight: 3\n"), "");
  EXPECT_NE(settings_error("ppo", "checkpoint_replay: false\n").find("--algo ppo has none"), std::string::npos);
  EXPECT_EQ(settings_error("dqn", "checkpoint_replay: false\n"), "");
  EXPECT_NE(settings_error("ppo", "eval_interval: 0\neval_periodic_episodes: 5\n").find("eval_interval is 0"),
            std::string::npos);
  EXPECT_EQ(settings_error("ppo", "eval_periodic_episodes: 5\n"), "");
  EXPECT_NE(settings_error("ppo", "env:\n  name: basic\n  frames:\n    stack: 8\n")
                .find("env.frames.stack is a frame pipeline setting, and env.frames.enabled is false"),
            std::string::npos);
  EXPECT_EQ(settings_error("ppo", "env:\n  name: basic\n  frames:\n    enabled: true\n    stack: 8\n"), "");
}

// A resume compares what the run uses: a default that changed in the other family's section (or in settings
// of another kind of env) since the run started is no difference; one it uses is named by its dotted key.
TEST(TrainConfig, AConfigDifferenceIsNamedByItsKeyAndLeavesOutWhatTheRunDoesNotUse) {
  const auto yaml_of = [](double ac_lr, double dqn_lr, int cartpole_steps) {
    TrainConfig c;
    ConfigSchema schema;
    c.describe(schema);
    c.algo = "dqn";
    c.ac.lr = ac_lr;
    c.dqn.lr = dqn_lr;
    c.env.cartpole.max_steps = cartpole_steps;
    c.env.game.frame_skip = 7;  // a scenario's setting, on CartPole
    return to_yaml(schema);
  };
  const std::string stored = yaml_of(0.0005, 0.0001, 500);
  EXPECT_FALSE(config_difference(stored, "stored", yaml_of(0.0007, 0.0001, 500), "now", {}).has_value());
  const std::optional<ConfigDifference> d =
      config_difference(stored, "stored", yaml_of(0.0005, 0.0002, 500), "now", {});
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->stored, "dqn.lr: 0.0001");
  EXPECT_EQ(d->now, "dqn.lr: 0.0002");
  const std::optional<ConfigDifference> env =
      config_difference(stored, "stored", yaml_of(0.0005, 0.0001, 200), "now", {});
  ASSERT_TRUE(env.has_value());
  EXPECT_EQ(env->stored, "env.cartpole.max_steps: 500");
  // A key the stored file lacks (a file written before the key existed) takes its default, which keeps the
  // behaviour from before the key: runs of earlier builds still resume and match their grids.
  std::string older = stored;
  const std::size_t line = older.find("  n_step:");
  ASSERT_NE(line, std::string::npos);
  older.erase(line, older.find('\n', line) + 1 - line);
  EXPECT_FALSE(config_difference(older, "config.yaml", stored, "now", {}).has_value());
}

TEST(TrainConfig, ARecurrentPolicyNeedsOneSharedTrunkAndWholeSequencesPerMinibatch) {
  EXPECT_EQ(settings_error("ppo", "ac:\n  gru: 64\n  trunk: separate\n"),
            "user.yaml:2: ac.gru is 64 but ac.trunk is separate; a recurrent policy needs one shared trunk, so set "
            "ac.trunk=shared (or ac.gru=0)");
  EXPECT_EQ(settings_error("ppo", "num_envs: 2\nac:\n  gru: 64\n  minibatches: 4\n"),
            "user.yaml:4: ac.minibatches is 4 but num_envs is 2; a recurrent PPO minibatch holds whole env sequences, "
            "so set ac.minibatches to at most 2 (or more envs)");
  EXPECT_EQ(settings_error("a2c", "num_envs: 2\nac:\n  gru: 64\n  minibatches: 4\n"),
            "user.yaml:4: ac.minibatches is a PPO setting, and --algo a2c is A2C; it would be ignored, so remove it");
  EXPECT_EQ(settings_error("iv-ppo", "num_envs: 4\nac:\n  gru: 64\n  minibatches: 4\n"), "");
  EXPECT_EQ(settings_error("ppo", "ac:\n  trunk: separate\n"), "");
}

}  // namespace
}  // namespace ivrl::agents
