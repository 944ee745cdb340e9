#include "core/json_reader.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "core/yaml_document.h"

namespace ivrl {

std::map<std::string, double> read_json_numbers(const std::string& path, std::set<std::string>* others) {
  const YAML::Node json = parse_yaml_document(read_file(path, kMaxJsonFileBytes), path);  // JSON is YAML
  if (!json.IsMap()) throw ConfigError(fmt::format("{}: not a JSON object; the file is damaged", path));
  std::map<std::string, double> numbers;
  for (const auto& item : json) {
    double value = 0;
    const bool quoted = item.second.Tag() == "!";  // "1" is a string in JSON, not a number
    // JSON has no infinity or NaN (ivrl writes null): YAML's .inf and .nan are not numbers here.
    if (item.second.IsScalar() && !quoted && YAML::convert<double>::decode(item.second, value) &&
        std::isfinite(value)) {
      numbers[item.first.Scalar()] = value;
    } else if (others != nullptr) {
      others->insert(item.first.IsScalar() ? item.first.Scalar() : std::string("?"));
    }
  }
  return numbers;
}

}  // namespace ivrl
