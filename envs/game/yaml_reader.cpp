#include "envs/game/yaml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/config.h"
#include "core/error.h"
#include "core/yaml_document.h"

namespace ivrl::envs::game {

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return parse_yaml_document(text, source);
  } catch (const ConfigError& e) {
    throw EnvError(e.what());
  }
}

YamlReader::YamlReader(const YAML::Node& node, std::string source, std::string path)
    : node_(node), source_(std::move(source)), path_(std::move(path)) {
  if (!node_.IsMap() && !node_.IsNull()) fail("expected a mapping of keys to values");
}

void YamlReader::fail(const YAML::Node& node, const std::string& key, const std::string& message) const {
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : node_.Mark().line + 1;
  throw EnvError(fmt::format("{}:{}: {}: {}", source_, line, path_of(key), message));
}

void YamlReader::fail(const std::string& message) const {
  throw EnvError(
      fmt::format("{}:{}: {}: {}", source_, node_.Mark().line + 1, path_.empty() ? "(top level)" : path_, message));
}

bool YamlReader::has(const std::string& key) const {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
  return node_.IsMap() && node_[key];
}

YAML::Node YamlReader::child(const std::string& key) {
  if (!has(key)) fail(fmt::format("required key '{}' is missing", path_of(key)));
  read_.insert(key);
  return node_[key];
}

namespace {
bool parse_double(const std::string& text, double* out) {
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, *out);
  return ec == std::errc() && ptr == end && !text.empty() && std::isfinite(*out);
}
std::string range_text(double min, double max) {
  return fmt::format("a number in [{}, {}]", min, max);
}
}  // namespace

double YamlReader::number(const std::string& key, double fallback, double min, double max) {
  if (!has(key)) return fallback;
  const YAML::Node node = child(key);
  double value = 0;
  if (!node.IsScalar() || !parse_double(node.Scalar(), &value) || value < min || value > max) {
    fail(node, key,
         fmt::format("'{}' is not {}", node.IsScalar() ? node.Scalar() : "(not a scalar)", range_text(min, max)));
  }
  return value;
}

int YamlReader::integer(const std::string& key, int fallback, int min, int max) {
  if (!has(key)) return fallback;
  const YAML::Node node = child(key);
  double value = 0;
  if (!node.IsScalar() || !parse_double(node.Scalar(), &value) || value != std::floor(value) || value < min ||
      value > max) {
    fail(node, key,
         fmt::format("'{}' is not an integer in [{}, {}]", node.IsScalar() ? node.Scalar() : "(not a scalar)", min,
                     max));
  }
  return static_cast<int>(value);
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node node = child(key);
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text == "true") return true;
  if (text == "false") return false;
  fail(node, key, fmt::format("'{}' is not true or false", text));
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const YAML::Node node = child(key);
  if (!node.IsScalar()) fail(node, key, "expected a string");
  return node.Scalar();
}

std::string YamlReader::required_text(const std::string& key) {
  const YAML::Node node = child(key);
  if (!node.IsScalar()) fail(node, key, "expected a string");
  return node.Scalar();
}

std::vector<std::string> YamlReader::texts(const std::string& key, const std::vector<std::string>& fallback) {
  if (!has(key)) return fallback;
  const YAML::Node node = child(key);
  if (!node.IsSequence()) fail(node, key, "expected a list of strings, e.g. [A, B]");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) fail(item, key, "expected a list of strings");
    out.push_back(item.Scalar());
  }
  return out;
}

Vec2 YamlReader::parse_point(const YAML::Node& node, const std::string& key) const {
  double x = 0;
  double y = 0;
  if (!node.IsSequence() || node.size() != 2 || !node[0].IsScalar() || !node[1].IsScalar() ||
      !parse_double(node[0].Scalar(), &x) || !parse_double(node[1].Scalar(), &y)) {
    fail(node, key, "expected a point [x, y] of two numbers");
  }
  if (std::abs(x) > kMaxPointCoordinate || std::abs(y) > kMaxPointCoordinate) {
    fail(node, key,
         fmt::format("[{}, {}] is outside the map range [-{}, {}]", x, y, kMaxPointCoordinate, kMaxPointCoordinate));
  }
  return {x, y};
}

Vec2 YamlReader::point(const std::string& key, Vec2 fallback) {
  if (!has(key)) return fallback;
  return parse_point(child(key), key);
}

YamlReader YamlReader::section(const std::string& key) {
  if (!has(key)) return YamlReader(YAML::Node(YAML::NodeType::Null), source_, path_of(key));
  return YamlReader(child(key), source_, path_of(key));
}

std::vector<YAML::Node> YamlReader::sequence(const std::string& key) {
  const YAML::Node node = child(key);
  if (!node.IsSequence()) fail(node, key, "expected a list");
  return std::vector<YAML::Node>(node.begin(), node.end());
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& pair : node_) {
    const std::string& key = pair.first.Scalar();  // parse_yaml admits only scalar keys
    if (read_.count(key) != 0) continue;
    const std::string hint = closest_match(key, asked_);
    fail(pair.first, key,
         fmt::format("unknown key{}; allowed here: {}", hint.empty() ? "" : "; did you mean '" + hint + "'?",
                     fmt::join(asked_, ", ")));
  }
}

}  // namespace ivrl::envs::game
