#pragma once
// The scenario files of envs/scenarios/, compiled into the library (see cmake/embed_scenarios.cmake).

#include <string>
#include <vector>

namespace ivrl::envs::game {

struct BuiltinScenario {
  std::string name;  ///< file name without .yaml, e.g. "defend_the_center"
  std::string text;  ///< the YAML
};

const std::vector<BuiltinScenario>& builtin_scenarios();

}  // namespace ivrl::envs::game
