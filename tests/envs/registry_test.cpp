#include "envs/registry.h"

#include <gtest/gtest.h>

#include "core/config.h"
#include "core/error.h"

namespace ivrl::envs {
namespace {

TEST(Registry, BuildsCartPoleWithItsConfig) {
  EnvConfig config;
  config.cartpole.max_steps = 7;
  const EnvFactory factory = make_env_factory(config);
  const auto env = factory(0);
  EXPECT_EQ(env->spec().name, "cartpole");
  EXPECT_EQ(env->spec().max_episode_tics, 7);
}

TEST(Registry, UnknownNameSuggestsTheClosest) {
  EnvConfig config;
  config.name = "cartpol";
  try {
    make_env_factory(config);
    FAIL() << "no error";
  } catch (const EnvError& e) {
    EXPECT_STREQ(e.what(),
                 "env 'cartpol' is unknown; did you mean 'cartpole'?; choose one of: cartpole, arena, deadly_corridor, "
                 "defend_the_center, defend_the_line (or a path to a scenario .yaml)");
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

TEST(Registry, EnvConfigLoadsFromYaml) {
  EnvConfig config;
  ConfigSchema schema;
  config.describe(schema);
  load_yaml_string("name: cartpole\ncartpole:\n  max_steps: 200\n", "env.yaml", schema);
  EXPECT_EQ(config.cartpole.max_steps, 200);
  EXPECT_THROW(load_yaml_string("cartpole:\n  max_steps: 0\n", "env.yaml", schema), ConfigError);
}

}  // namespace
}  // namespace ivrl::envs
