#pragma once
// Typed configuration. A config is a plain struct whose fields carry their defaults; its
// `describe(ConfigSchema&)` names each field with a one-line doc and its allowed values. The schema then
// loads YAML into the struct, applies `--set a.b=value` overrides and writes the resolved config back out,
// rejecting unknown keys, wrong types and out-of-range values with messages that name the key and value.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace YAML {
class Node;
}

namespace ivrl {

/// Pointer to the struct member a field reads and writes.
using FieldTarget = std::variant<bool*, int*, std::int64_t*, std::uint64_t*, float*, double*, std::string*,
                                 std::vector<std::string>*, std::vector<double>*, std::vector<std::int64_t>*>;

/// One named, documented, constrained config field.
class ConfigField {
 public:
  ConfigField(std::string key, FieldTarget target, std::string doc)
      : key_(std::move(key)), target_(target), doc_(std::move(doc)) {}

  /// Values must be ≥ `bound` (numbers; for lists, every element).
  ConfigField& min(double bound);
  /// Values must be > `bound`.
  ConfigField& greater_than(double bound);
  /// Values must be ≤ `bound`.
  ConfigField& max(double bound);
  /// Strings (or each list element) must be one of `allowed`.
  ConfigField& choices(std::vector<std::string> allowed);
  /// Lists may hold at most `count` elements (default kDefaultMaxItems).
  ConfigField& max_items(std::size_t count);

  const std::string& key() const { return key_; }
  const std::string& doc() const { return doc_; }
  const FieldTarget& target() const { return target_; }
  const std::optional<double>& min_bound() const { return min_; }
  bool min_is_strict() const { return min_strict_; }
  const std::optional<double>& max_bound() const { return max_; }
  const std::vector<std::string>& allowed() const { return choices_; }
  std::size_t max_item_count() const { return max_items_; }
  /// Where the value was last set from ("file.yaml:12", "--set a=b"); empty while it holds its default.
  const std::string& assigned_from() const { return assigned_from_; }
  void mark_assigned(std::string where) { assigned_from_ = std::move(where); }

  /// The longest list a field accepts unless it says otherwise.
  static constexpr std::size_t kDefaultMaxItems = 256;

 private:
  std::string key_;
  FieldTarget target_;
  std::string doc_;
  std::optional<double> min_;
  bool min_strict_ = false;
  std::optional<double> max_;
  std::vector<std::string> choices_;
  std::size_t max_items_ = kDefaultMaxItems;
  std::string assigned_from_;
};

/// The fields and nested sections of one config struct, pointing into a live instance of it.
class ConfigSchema {
 public:
  explicit ConfigSchema(std::string path = "") : path_(std::move(path)) {}
  ConfigSchema(const ConfigSchema&) = delete;
  ConfigSchema& operator=(const ConfigSchema&) = delete;

  /// Registers `*value` under `key`; the current value is the default.
  template <class T>
  ConfigField& add(std::string key, T* value, std::string doc) {
    return add_field(std::move(key), FieldTarget{value}, std::move(doc));
  }

  /// Registers a nested config struct (anything with `describe(ConfigSchema&)`) under `key`.
  template <class Config>
  ConfigSchema& section(std::string key, Config* config, std::string doc) {
    ConfigSchema& child = add_section(std::move(key), std::move(doc));
    config->describe(child);
    return child;
  }

  /// Dotted path of this section from the root ("" for the root).
  const std::string& path() const { return path_; }

  struct Entry {
    std::string key;
    std::string doc;
    std::unique_ptr<ConfigField> field;     ///< set for a value
    std::unique_ptr<ConfigSchema> section;  ///< set for a nested section
  };
  const std::vector<Entry>& entries() const { return entries_; }
  /// The entry named `key` directly in this section, or nullptr.
  const Entry* find(std::string_view key) const;

 private:
  ConfigField& add_field(std::string key, FieldTarget target, std::string doc);
  ConfigSchema& add_section(std::string key, std::string doc);
  void check_new_key(const std::string& key) const;

  std::string path_;
  std::vector<Entry> entries_;
};

/// The largest config file load_yaml_file reads.
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;

/// Overlays the YAML file at `path` (a regular file of at most kMaxConfigFileBytes) onto the fields of
/// `schema`. Throws ConfigError naming the file and line. The YAML is strict (parse_yaml_document): one
/// document, no duplicate keys, no anchors or aliases, plain keys.
void load_yaml_file(const std::string& path, ConfigSchema& schema);
/// Overlays YAML `text` onto `schema`; `source` names it in messages (e.g. a file name).
void load_yaml_string(const std::string& text, const std::string& source, ConfigSchema& schema);
/// Overlays an already parsed document (from parse_yaml_document) onto `schema`, for a file whose other keys
/// its reader takes out first; messages name `source` and the node's line.
void load_yaml_node(const YAML::Node& document, const std::string& source, ConfigSchema& schema);
/// Applies one `dotted.key=value` override (value in YAML syntax). Throws ConfigError naming the override.
void apply_override(ConfigSchema& schema, const std::string& assignment);
/// Sets the field at `dotted_key` from YAML scalar text; `source` names where it came from (e.g. a flag).
void set_field(ConfigSchema& schema, const std::string& dotted_key, const std::string& value,
               const std::string& source);
/// The schema's current values as YAML, each field followed by its doc as a comment.
std::string to_yaml(const ConfigSchema& schema);
/// The schema's current values as YAML without the doc comments: what two configs are compared by.
std::string to_plain_yaml(const ConfigSchema& schema);

/// A field that was set (not left at its default), with where from.
struct AssignedField {
  std::string key;     ///< dotted key
  std::string source;  ///< "file.yaml:12", "--set a=b", "--steps 10"
};
/// The fields of `schema` set since it was built or since the last forget_assignments, in schema order.
std::vector<AssignedField> assigned_fields(const ConfigSchema& schema);
/// Forgets where every field of `schema` was set from (values are kept): after shipped presets, so that only
/// what the user set is reported.
void forget_assignments(ConfigSchema& schema);

/// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);
/// Edit distance (optimal string alignment: adjacent transpositions count 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace ivrl
