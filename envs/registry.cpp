#include "envs/registry.h"

#include <fmt/format.h>

#include "core/config.h"
#include "core/error.h"

namespace ivrl::envs {

void EnvConfig::describe(ConfigSchema& schema) {
  schema.add("name", &name, "environment: " + fmt::format("{}", fmt::join(builtin_env_names(), ", ")));
  schema.section("cartpole", &cartpole, "CartPole settings");
}

std::vector<std::string> builtin_env_names() {
  return {"cartpole"};
}

EnvFactory make_env_factory(const EnvConfig& config) {
  if (config.name == "cartpole") {
    const CartPoleConfig cartpole = config.cartpole;
    return [cartpole](int) { return std::make_unique<CartPole>(cartpole); };
  }
  const std::vector<std::string> names = builtin_env_names();
  const std::string hint = closest_match(config.name, names);
  throw EnvError(fmt::format("env '{}' is unknown{}; choose one of: {}", config.name,
                             hint.empty() ? "" : "; did you mean '" + hint + "'?", fmt::join(names, ", ")));
}

}  // namespace ivrl::envs
