#pragma once
// Strict reading of one YAML mapping of a data file: typed getters with ranges, located one-line errors
// ("file:line: key: problem"), and finish() rejecting every key that was not read.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "envs/game/geometry.h"

namespace ivrl::envs::game {

/// The largest |x| or |y| of a point a data file may give (Doom's map range).
inline constexpr double kMaxPointCoordinate = 32768;

class YamlReader {
 public:
  /// Reads `node` (must be a mapping) found at dotted `path` of the file `source`.
  YamlReader(const YAML::Node& node, std::string source, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  /// A required string.
  std::string required_text(const std::string& key);
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback);
  /// An [x, y] pair.
  Vec2 point(const std::string& key, Vec2 fallback);
  /// The node under `key` (required), marked as read.
  YAML::Node child(const std::string& key);
  /// A nested mapping reader (an absent key reads as an empty mapping).
  YamlReader section(const std::string& key);
  /// The items of a required sequence.
  std::vector<YAML::Node> sequence(const std::string& key);
  /// Throws EnvError naming every key that was present but not read.
  void finish() const;

  /// Throws EnvError located at `node` ("file:line: path.key: message").
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& message) const;
  /// Throws EnvError located at this mapping.
  [[noreturn]] void fail(const std::string& message) const;
  const std::string& source() const { return source_; }
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  /// Parses `node` as an [x, y] pair.
  Vec2 parse_point(const YAML::Node& node, const std::string& key) const;

 private:
  const YAML::Node* find(const std::string& key) const;
  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> read_;              ///< keys consumed
  mutable std::vector<std::string> asked_;  ///< keys looked up, in order: what this mapping allows
};

/// Parses `text` as strict YAML (parse_yaml_document), turning its errors into EnvError("source:line: ...").
YAML::Node parse_yaml(const std::string& text, const std::string& source);

}  // namespace ivrl::envs::game
