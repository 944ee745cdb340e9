#pragma once
// The shipped training presets (tools/presets/<preset>__<algo>__<env>.yaml), compiled in.

#include <optional>
#include <string>
#include <vector>

#include "core/builtin_text.h"

namespace ivrl::tools {

const std::vector<BuiltinText>& builtin_presets();

/// The YAML of preset `preset` for (algo, env), if shipped.
inline std::optional<std::string> preset_text(const std::string& preset, const std::string& algo,
                                              const std::string& env) {
  const std::string name = preset + "__" + algo + "__" + env;
  for (const BuiltinText& text : builtin_presets()) {
    if (text.name == name) return text.text;
  }
  return std::nullopt;
}

/// The preset names shipped for (algo, env).
inline std::vector<std::string> presets_for(const std::string& algo, const std::string& env) {
  std::vector<std::string> names;
  const std::string suffix = "__" + algo + "__" + env;
  for (const BuiltinText& text : builtin_presets()) {
    if (text.name.size() > suffix.size() &&
        text.name.compare(text.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      names.push_back(text.name.substr(0, text.name.size() - suffix.size()));
    }
  }
  return names;
}

}  // namespace ivrl::tools
