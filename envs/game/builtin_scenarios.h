#pragma once
// The scenario files of envs/scenarios/, compiled into the library (see cmake/embed_scenarios.cmake).

#include <string>
#include <vector>

#include "core/builtin_text.h"

namespace ivrl::envs::game {

/// Every built-in scenario: name = file name without .yaml (e.g. "defend_the_center"), text = its YAML.
const std::vector<BuiltinText>& builtin_scenarios();

}  // namespace ivrl::envs::game
