#pragma once
// The shipped training presets, compiled in from tools/presets/*.yaml. A preset is layers, loaded in order,
// each setting what it names over the layers before it:
//   1. PRESET__FAMILY__KIND.yaml  the family base (required: without it the preset is not shipped)
//   2. PRESET__FAMILY__ENV.yaml   the family's overlay for one scenario
//   3. PRESET__ALGO__KIND.yaml    one algorithm's overlay
//   4. PRESET__ALGO__ENV.yaml     one algorithm's overlay for one scenario
// FAMILY is the algorithm family whose settings the algorithm shares (dqn-family: dqn, double-dqn,
// dueling-dqn, iv-dqn; a2c-family: a2c, iv-a2c; ppo-family: ppo, iv-ppo); KIND is "scenarios" for the
// built-in first-person scenarios (layers 2 and 4 then apply per scenario) and the env's name otherwise
// (cartpole). The resolved config a run writes is complete whatever the layers.

#include <string>
#include <vector>

#include "core/builtin_text.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::tools {

const std::vector<BuiltinText>& builtin_presets();

/// One layer of a preset: its file (for error messages) and text.
struct PresetLayer {
  std::string file;  ///< "tools/presets/NAME.yaml"
  std::string text;
};

/// The layers of preset `preset` for (algo, env) in the order they apply; empty when it is not shipped.
std::vector<PresetLayer> preset_layers(const std::string& preset, const std::string& algo, const std::string& env);

/// Loads `layers` into `schema` in order; errors name the layer's file and line. Throws ConfigError.
void load_preset(const std::vector<PresetLayer>& layers, ConfigSchema& schema);

/// The preset names shipped for (algo, env).
std::vector<std::string> presets_for(const std::string& algo, const std::string& env);

}  // namespace ivrl::tools
