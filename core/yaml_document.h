#pragma once
// Strict YAML parsing for every file ivrl reads (configs, scenarios, checkpoint metadata): the text is
// checked event by event before any node is built, so hostile YAML is refused with one located line instead
// of being silently merged, expanded or truncated.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace ivrl {

/// What a YAML text may hold.
struct YamlLimits {
  std::size_t max_depth = 32;       ///< nested mappings and sequences
  std::size_t max_nodes = 1000000;  ///< scalars, mappings and sequences in all
};

/// Parses `text` (one YAML document, or none) after checking it: no second document, no anchors or aliases,
/// mapping keys that are plain scalars, no key twice in one mapping, nesting and size within `limits`.
/// Throws ConfigError "source:line: problem; fix" (exit 2).
YAML::Node parse_yaml_document(const std::string& text, const std::string& source, const YamlLimits& limits = {});

}  // namespace ivrl
