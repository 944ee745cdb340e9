#include "tools/presets.h"

#include <algorithm>
#include <optional>

#include "agents/train_config.h"
#include "core/config.h"
#include "envs/registry.h"

namespace ivrl::tools {

namespace {

const std::string* find_preset(const std::string& name) {
  for (const BuiltinText& text : builtin_presets()) {
    if (text.name == name) return &text.text;
  }
  return nullptr;
}

bool is_builtin_scenario(const std::string& env) {
  const std::vector<std::string> names = envs::builtin_env_names();
  envs::EnvConfig config;
  config.name = env;
  return std::find(names.begin(), names.end(), env) != names.end() && envs::is_scenario(config);
}

}  // namespace

std::vector<PresetLayer> preset_layers(const std::string& preset, const std::string& algo, const std::string& env) {
  const auto& names = agents::algorithm_names();
  if (std::find(names.begin(), names.end(), algo) == names.end()) return {};
  const std::string family = agents::algorithm_family(algo) + "-family";
  const bool scenario = is_builtin_scenario(env);
  const std::string kind = scenario ? "scenarios" : env;
  std::vector<std::string> candidates = {preset + "__" + family + "__" + kind};
  if (scenario) candidates.push_back(preset + "__" + family + "__" + env);
  candidates.push_back(preset + "__" + algo + "__" + kind);
  if (scenario) candidates.push_back(preset + "__" + algo + "__" + env);
  std::vector<PresetLayer> layers;
  for (const std::string& name : candidates) {
    const std::string* text = find_preset(name);
    if (text == nullptr && layers.empty()) return {};  // no family base: not shipped
    if (text != nullptr) layers.push_back(PresetLayer{"tools/presets/" + name + ".yaml", *text});
  }
  return layers;
}

void load_preset(const std::vector<PresetLayer>& layers, ConfigSchema& schema) {
  for (const PresetLayer& layer : layers) load_yaml_string(layer.text, layer.file, schema);
}

std::vector<std::string> presets_for(const std::string& algo, const std::string& env) {
  std::vector<std::string> presets;
  for (const BuiltinText& text : builtin_presets()) {
    const std::string preset = text.name.substr(0, text.name.find("__"));
    if (std::find(presets.begin(), presets.end(), preset) == presets.end() &&
        !preset_layers(preset, algo, env).empty()) {
      presets.push_back(preset);
    }
  }
  return presets;
}

}  // namespace ivrl::tools
