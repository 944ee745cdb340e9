#pragma once
// The env flags shared by ivrl-bench and ivrl-rollout (--env, --frame-skip, --resolution, --format,
// --buttons), applied to an EnvConfig through its schema so that bad values get the same one-line errors as
// config files.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <string>

#include "core/config.h"
#include "core/error.h"
#include "envs/registry.h"
#include "tools/cli.h"

namespace ivrl::tools {

struct EnvFlags {
  std::string env, frame_skip, resolution, format, buttons;

  /// Registers the flags on `app`; `with_buttons` adds --buttons.
  void add_to(CLI::App& app, bool with_buttons) {
    app.add_option("--env", env,
                   fmt::format("environment: {}, or a scenario .yaml", fmt::join(envs::builtin_env_names(), ", ")))
        ->required();
    app.add_option("--frame-skip", frame_skip, "tics per agent step (game envs; default 4)");
    app.add_option("--resolution", resolution, "render resolution WxH (game envs; default 160x120)");
    app.add_option("--format", format, "gray|rgb (game envs; default gray)");
    if (with_buttons) app.add_option("--buttons", buttons, "comma-separated buttons replacing the scenario's");
  }

  /// Applies the given flags to the env section `prefix` (e.g. "env") of `schema`.
  void apply(ConfigSchema& schema, const std::string& prefix) const {
    const std::string p = prefix.empty() ? "" : prefix + ".";
    apply_flag(schema, p + "name", "--env", env);
    apply_flag(schema, p + "game.frame_skip", "--frame-skip", frame_skip);
    apply_flag(schema, p + "game.format", "--format", format);
    if (!resolution.empty()) {
      const std::size_t x = resolution.find('x');
      if (x == std::string::npos || x == 0 || x + 1 == resolution.size()) {
        throw UsageError(fmt::format("--resolution {}: expected WIDTHxHEIGHT, e.g. 160x120", resolution));
      }
      const std::string source = "--resolution " + resolution;
      set_field(schema, p + "game.width", resolution.substr(0, x), source);
      set_field(schema, p + "game.height", resolution.substr(x + 1), source);
    }
    if (!buttons.empty()) {
      // Every comma separates two names (YAML would drop a trailing one and refuse a leading one).
      const std::string padded = "," + buttons + ",";
      for (std::size_t at = 0; at + 1 < padded.size(); at = padded.find(',', at + 1)) {
        if (padded.find_first_not_of(" \t", at + 1) == padded.find(',', at + 1)) {
          throw UsageError(fmt::format("--buttons {}: a button name is empty; give B1,B2,...", printable(buttons)));
        }
      }
      set_field(schema, p + "game.buttons", "[" + buttons + "]", "--buttons " + buttons);
    }
  }

  /// Rejects game-only flags for an env without pixels.
  void check_applicable(const envs::EnvSpec& spec) const {
    if (spec.obs_type == envs::ObsType::kPixels) return;
    const std::pair<const std::string*, const char*> game_only[] = {
        {&frame_skip, "--frame-skip"}, {&resolution, "--resolution"}, {&format, "--format"}, {&buttons, "--buttons"}};
    for (const auto& [value, name] : game_only) {
      if (!value->empty()) {
        throw UsageError(
            fmt::format("{} {}: applies to pixel environments only; '{}' has a vector observation, "
                        "drop the flag",
                        name, *value, spec.name));
      }
    }
  }
};

}  // namespace ivrl::tools
