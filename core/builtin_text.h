#pragma once
// A text file compiled into a library (cmake/embed_scenarios.cmake): scenarios, presets.

#include <string>

namespace ivrl {

struct BuiltinText {
  std::string name;  ///< the file's base name, e.g. "defend_the_center"
  std::string text;  ///< its contents
};

}  // namespace ivrl
