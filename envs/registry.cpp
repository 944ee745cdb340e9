#include "envs/registry.h"

#include <fmt/format.h>

#include "core/config.h"
#include "core/error.h"
#include "envs/game/builtin_scenarios.h"
#include "envs/recall.h"

namespace ivrl::envs {

void EnvConfig::describe(ConfigSchema& schema) {
  schema.add("name", &name,
             fmt::format("environment: {}, or a path to a scenario .yaml", fmt::join(builtin_env_names(), ", ")));
  schema.section("cartpole", &cartpole, "CartPole settings");
  schema.section("game", &game, "first-person game settings (scenarios)");
  schema.section("frames", &frames, "frame preprocessing: gray, crop, resize, stack (pixel envs)");
}

std::vector<std::string> builtin_env_names() {
  std::vector<std::string> names = {"cartpole", "lure", "recall"};
  for (const BuiltinText& scenario : game::builtin_scenarios()) names.push_back(scenario.name);
  return names;
}

namespace {
bool looks_like_path(const std::string& name) {
  return name.find('/') != std::string::npos || (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
}

const BuiltinText* builtin_scenario(const std::string& name) {
  for (const BuiltinText& scenario : game::builtin_scenarios()) {
    if (scenario.name == name) return &scenario;
  }
  return nullptr;
}

[[noreturn]] void throw_unknown_env(const std::string& name) {
  const std::vector<std::string> names = builtin_env_names();
  const std::string hint = closest_match(name, names);
  throw EnvError(fmt::format("env '{}' is unknown{}; choose one of: {} (or a path to a scenario .yaml)", name,
                             hint.empty() ? "" : "; did you mean '" + hint + "'?", fmt::join(names, ", ")));
}

std::shared_ptr<const game::Scenario> find_scenario(const EnvConfig& config) {
  if (!config.scenario_text.empty()) {
    return game::parse_scenario(config.scenario_text, config.name);
  }
  if (const BuiltinText* scenario = builtin_scenario(config.name)) {
    return game::parse_scenario(scenario->text, "envs/scenarios/" + config.name + ".yaml");
  }
  if (looks_like_path(config.name)) return game::load_scenario_file(config.name);
  return nullptr;
}
}  // namespace

bool is_scenario(const EnvConfig& config) {
  return config.name != "cartpole" && config.name != "lure" && config.name != "recall";
}

std::string inert_env_setting(const EnvConfig& config, const std::string& key) {
  const auto starts = [&](const char* prefix) { return key.rfind(prefix, 0) == 0; };
  if ((starts("game.") || starts("frames.")) && !is_scenario(config)) {
    return fmt::format("a setting of the first-person scenarios, and the env is {}", config.name);
  }
  if (starts("frames.") && key != "frames.enabled" && !config.frames.enabled) {
    return "a frame pipeline setting, and env.frames.enabled is false (raw frames, no crop, resize or stack)";
  }
  if (starts("cartpole.") && config.name != "cartpole") {
    return fmt::format("a CartPole setting, and the env is {}", config.name);
  }
  return "";
}

std::string scenario_text_of(const EnvConfig& config) {
  if (!is_scenario(config)) return "";
  if (!config.scenario_text.empty()) return config.scenario_text;
  if (const BuiltinText* scenario = builtin_scenario(config.name)) return scenario->text;
  if (looks_like_path(config.name)) return game::read_scenario_file(config.name);
  return "";  // an unknown name: make_env_factory says so
}

EnvFactory make_env_factory(const EnvConfig& config) {
  if (config.name == "cartpole") {
    const CartPoleConfig cartpole = config.cartpole;
    return [cartpole](int) { return std::make_unique<CartPole>(cartpole); };
  }
  if (config.name == "lure") return [](int) { return std::make_unique<Lure>(); };
  if (config.name == "recall") return [](int) { return std::make_unique<Recall>(); };
  if (auto scenario = find_scenario(config)) {
    auto assets = game::make_assets();
    const game::GameEnvConfig settings = config.game;
    game::render_options(settings);  // rejects bad settings before any env is built
    EnvFactory make_game = [scenario, assets, settings](int) -> std::unique_ptr<Env> {
      return std::make_unique<game::GameEnv>(scenario, assets, settings);
    };
    if (!config.frames.enabled) return make_game;
    const FramePipelineConfig frames = config.frames;
    FramePipelineEnv probe(make_game(0), frames);  // rejects a bad crop before any env is built
    return [make_game, frames](int index) -> std::unique_ptr<Env> {
      return std::make_unique<FramePipelineEnv>(make_game(index), frames);
    };
  }
  throw_unknown_env(config.name);
}

void check_env_config(const EnvConfig& config) {
  if (!is_scenario(config)) return;
  if (!find_scenario(config)) throw_unknown_env(config.name);
  game::render_options(config.game);
}

}  // namespace ivrl::envs
