#pragma once
// The training flags ivrl-train and `ivrl-bench train --algo` share, and the one way a training config is
// resolved from them: defaults < preset (tools/presets.h) < --config < flags < --set, then the switches
// --algo implies and the check that every setting applies.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <string>
#include <vector>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/error.h"
#include "envs/registry.h"
#include "tools/cli.h"
#include "tools/presets.h"

namespace ivrl::tools {

struct TrainFlags {
  std::string algo, env, preset = "tuned", config, steps, seed, num_envs, device;
  std::vector<std::string> sets;
  bool preset_named = false;  ///< --preset was given (then it must exist)

  /// Registers the flags on `app`; `steps_doc` documents --steps (empty: no --steps flag); `required`: --algo
  /// and --env must be given.
  void add_to(CLI::App& app, const std::string& steps_doc, bool required = true) {
    app.add_option("--algo", algo, "dqn, double-dqn, dueling-dqn, iv-dqn, a2c, ppo, iv-a2c, iv-ppo")
        ->required(required);
    app.add_option("--env", env, fmt::format("{}, or a scenario .yaml", fmt::join(envs::builtin_env_names(), ", ")))
        ->required(required);
    app.add_option("--preset", preset, "shipped settings for (algo, env): tuned (default) or paper");
    app.add_option("--config", config, "YAML overlaid on the preset");
    if (!steps_doc.empty()) app.add_option("--steps", steps, steps_doc);
    app.add_option("--seed", seed, "run seed");
    app.add_option("--num-envs", num_envs, "envs stepped together");
    app.add_option("--device", device, "cpu, cuda or auto");
    app.add_option("--set", sets, "key=value override, applied last (repeatable)");
  }

  /// Resolves `out` (described by `schema`) from the flags. Throws UsageError or ConfigError.
  void resolve(agents::TrainConfig& out, ConfigSchema& schema) const {
    apply_flag(schema, "algo", "--algo", algo);
    apply_flag(schema, "env.name", "--env", env);
    apply_preset(schema);
    forget_assignments(schema);  // from here on, what is set is the user's
    if (!config.empty()) load_yaml_file(config, schema);
    apply_flag(schema, "steps", "--steps", steps);
    apply_flag(schema, "seed", "--seed", seed);
    apply_flag(schema, "num_envs", "--num-envs", num_envs);
    apply_flag(schema, "device", "--device", device);
    for (const std::string& assignment : sets) apply_override(schema, assignment);
    check_algo_and_env_from_flags(schema);
    out.apply_algorithm();
    agents::check_settings_apply(out, schema);
  }

 private:
  // Throws ConfigError when --config or --set chose the algorithm or the env: the preset was picked from
  // --algo and --env, so another one would train with settings meant for something else.
  static void check_algo_and_env_from_flags(const ConfigSchema& schema) {
    for (const AssignedField& field : assigned_fields(schema)) {
      const char* flag = field.key == "algo" ? "--algo" : field.key == "env.name" ? "--env" : nullptr;
      if (flag == nullptr) continue;
      throw ConfigError(
          fmt::format("{}: {} is chosen by {}, which also picks the preset; remove it and pass {} instead",
                      field.source, field.key, flag, flag));
    }
  }

  // Loads the preset for (algo, env): a named preset must exist; the default "tuned" may be absent.
  void apply_preset(ConfigSchema& schema) const {
    const std::vector<PresetLayer> layers = preset_layers(preset, algo, env);
    if (!layers.empty()) {
      load_preset(layers, schema);
      return;
    }
    if (!preset_named) return;
    const std::vector<std::string> names = presets_for(algo, env);
    throw UsageError(fmt::format("--preset {}: none shipped for --algo {} --env {}; available: {}", preset, algo, env,
                                 names.empty() ? "none (defaults apply)" : fmt::format("{}", fmt::join(names, ", "))));
  }
};

}  // namespace ivrl::tools
