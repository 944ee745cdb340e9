// The layered presets: which ones are shipped, that each resolves to a config the run accepts, and that the
// layers give the values the presets documented before they were split (one file per (algo, env)).

#include "tools/presets.h"

#include <gtest/gtest.h>

#include <set>

#include "agents/train_config.h"
#include "core/config.h"
#include "envs/registry.h"

namespace ivrl::tools {
namespace {

const std::vector<std::string> kScenarios = {
    "defend_the_center", "defend_the_line",  "deadly_corridor",          "arena",      "basic",
    "take_cover",        "health_gathering", "health_gathering_supreme", "my_way_home"};

// The resolved config of a preset, as ivrl-train builds it (algo and env first, then the layers).
agents::TrainConfig resolve(const std::string& preset, const std::string& algo, const std::string& env) {
  agents::TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  config.env.name = env;
  const std::vector<PresetLayer> layers = preset_layers(preset, algo, env);
  EXPECT_FALSE(layers.empty()) << preset << " " << algo << " " << env;
  load_preset(layers, schema);
  config.apply_algorithm();
  agents::check_settings_apply(config, schema);  // no layer sets what this (algo, env) would ignore
  return config;
}

TEST(Presets, TunedForEveryAlgorithmAndEnvPaperForEveryScenario) {
  int shipped = 0;
  for (const std::string& algo : agents::algorithm_names()) {
    for (const std::string& env : kScenarios) {
      EXPECT_EQ(presets_for(algo, env), (std::vector<std::string>{"paper", "tuned"})) << algo << " " << env;
      resolve("tuned", algo, env);
      resolve("paper", algo, env);
      shipped += 2;
    }
    EXPECT_EQ(presets_for(algo, "cartpole"), (std::vector<std::string>{"tuned"})) << algo;
    resolve("tuned", algo, "cartpole");
    ++shipped;
    EXPECT_TRUE(preset_layers("paper", algo, "cartpole").empty()) << algo;
    EXPECT_TRUE(preset_layers("tuned", algo, "lure").empty()) << algo;
    EXPECT_TRUE(preset_layers("tuned", algo, "my_scenario.yaml").empty()) << algo;
  }
  EXPECT_EQ(shipped, 8 * 9 * 2 + 8);  // 9 scenarios × {tuned, paper} and CartPole × tuned, per algorithm
  EXPECT_TRUE(preset_layers("tuned", "sac", "defend_the_center").empty());
  EXPECT_TRUE(preset_layers("papr", "dqn", "defend_the_center").empty());
}

TEST(Presets, EveryFileIsALayerOfSomePreset) {
  std::set<std::string> used;
  for (const char* preset : {"tuned", "paper"}) {
    for (const std::string& algo : agents::algorithm_names()) {
      for (const std::string& env : envs::builtin_env_names()) {
        for (const PresetLayer& layer : preset_layers(preset, algo, env)) used.insert(layer.file);
      }
    }
  }
  for (const BuiltinText& text : builtin_presets()) {
    EXPECT_EQ(used.count("tools/presets/" + text.name + ".yaml"), 1U) << text.name << " is never loaded";
  }
}

TEST(Presets, LayersApplyInOrderAndGiveTheDocumentedValues) {
  // IV-PPO's paper preset is the PPO family base plus its own overlay.
  const std::vector<PresetLayer> layers = preset_layers("paper", "iv-ppo", "arena");
  ASSERT_EQ(layers.size(), 2U);
  EXPECT_EQ(layers[0].file, "tools/presets/paper__ppo-family__scenarios.yaml");
  EXPECT_EQ(layers[1].file, "tools/presets/paper__iv-ppo__scenarios.yaml");
  const agents::TrainConfig iv_ppo = resolve("paper", "iv-ppo", "arena");
  const agents::TrainConfig ppo = resolve("paper", "ppo", "arena");
  EXPECT_EQ(iv_ppo.ac.trunk, "separate");
  EXPECT_DOUBLE_EQ(iv_ppo.ac.critic_lr, 0.0005);
  EXPECT_EQ(ppo.ac.trunk, "shared");
  EXPECT_DOUBLE_EQ(ppo.ac.critic_lr, 0.0001);
  EXPECT_EQ(ppo.ac.epochs, iv_ppo.ac.epochs);
  // The needs head's lr is the IV agents' own (a baseline has no needs head to set it for).
  EXPECT_DOUBLE_EQ(iv_ppo.ac.needs_lr, 0.0001);
  EXPECT_DOUBLE_EQ(resolve("paper", "iv-a2c", "arena").ac.needs_lr, 0.0001);
  EXPECT_DOUBLE_EQ(resolve("paper", "a2c", "arena").ac.needs_lr, 0);

  const agents::TrainConfig paper_dqn = resolve("paper", "iv-dqn", "deadly_corridor");
  EXPECT_EQ(paper_dqn.env.game.width, 640);
  EXPECT_EQ(paper_dqn.env.game.format, "rgb");
  EXPECT_EQ(paper_dqn.env.game.frame_skip, 2);
  EXPECT_EQ(paper_dqn.dqn.epsilon_schedule, "episodes");
  EXPECT_EQ(paper_dqn.dqn.train_freq, 100);
  EXPECT_TRUE(paper_dqn.dqn.innate);

  const agents::TrainConfig tuned_ppo = resolve("tuned", "ppo", "defend_the_line");
  EXPECT_EQ(tuned_ppo.num_envs, 8);
  EXPECT_EQ(tuned_ppo.ac.n_steps, 128);
  EXPECT_EQ(tuned_ppo.ac.cnn, "light");
  EXPECT_EQ(tuned_ppo.env.frames.stack, 4);

  // The DQN family on vector envs (issue 13): 8 envs, the light CNN with a shared 256-unit trunk layer,
  // linear heads, replay ratio 1/16; the paper preset keeps the reference's single env.
  const agents::TrainConfig tuned_dqn = resolve("tuned", "iv-dqn", "defend_the_center");
  EXPECT_EQ(tuned_dqn.num_envs, 8);
  EXPECT_EQ(tuned_dqn.dqn.cnn, "light");
  EXPECT_EQ(tuned_dqn.dqn.trunk_fc, 256);
  EXPECT_EQ(tuned_dqn.dqn.hidden, 0);
  EXPECT_EQ(tuned_dqn.dqn.train_freq, 16);
  EXPECT_EQ(tuned_dqn.dqn.batch_size, 32);
  EXPECT_EQ(tuned_dqn.dqn.n_step, 3);
  EXPECT_EQ(tuned_dqn.dqn.target_update_interval, 8000);
  EXPECT_EQ(resolve("paper", "dqn", "defend_the_center").num_envs, 1);

  const agents::TrainConfig cartpole = resolve("tuned", "double-dqn", "cartpole");
  EXPECT_EQ(cartpole.steps, 40000);
  EXPECT_EQ(cartpole.dqn.mlp_hidden, (std::vector<std::int64_t>{128, 128}));
  EXPECT_TRUE(cartpole.dqn.double_q);
  const agents::TrainConfig a2c = resolve("tuned", "iv-a2c", "cartpole");
  EXPECT_EQ(a2c.ac.optimizer, "rmsprop");
  EXPECT_EQ(a2c.ac.n_steps, 5);
}

}  // namespace
}  // namespace ivrl::tools
