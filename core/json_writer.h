#pragma once
// A flat JSON object of numbers and strings, for tool outputs (ivrl-bench, ivrl-eval, ivrl-rollout).

#include <string>
#include <utility>
#include <vector>

namespace ivrl {

class JsonObject {
 public:
  /// Adds `key: value`; non-finite numbers become null (JSON has no NaN).
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  /// The object, pretty-printed with one key per line.
  std::string dump() const;
  /// Writes dump() to `path` atomically. Throws IoError.
  void write(const std::string& path) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;  ///< key, encoded value
};

/// `text` as a JSON string literal, quotes included.
std::string json_quote(const std::string& text);

}  // namespace ivrl
