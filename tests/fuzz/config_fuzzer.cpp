// Fuzzes the config loader (core/config.cpp and the strict YAML reader) with ivrl-train's whole schema: any
// text either overlays the config or is a ConfigError; the checks ivrl-train runs next must not crash either.

#include <cstddef>
#include <cstdint>
#include <string>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ivrl::agents::TrainConfig config;
  ivrl::ConfigSchema schema;
  config.describe(schema);
  try {
    ivrl::load_yaml_string(text, "fuzz.yaml", schema);
    config.apply_algorithm();
    ivrl::agents::check_settings_apply(config, schema);
  } catch (const ivrl::ConfigError&) {
    return 0;
  }
  // What loaded round-trips: the resolved YAML loads again into a fresh schema.
  ivrl::agents::TrainConfig again;
  ivrl::ConfigSchema again_schema;
  again.describe(again_schema);
  ivrl::load_yaml_string(ivrl::to_yaml(schema), "resolved.yaml", again_schema);
  if (ivrl::to_plain_yaml(again_schema) != ivrl::to_plain_yaml(schema)) __builtin_trap();
  return 0;
}
