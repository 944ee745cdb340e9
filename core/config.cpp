#include "core/config.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"
#include "core/yaml_document.h"

namespace ivrl {

ConfigField& ConfigField::min(double bound) {
  min_ = bound;
  min_strict_ = false;
  return *this;
}

ConfigField& ConfigField::greater_than(double bound) {
  min_ = bound;
  min_strict_ = true;
  return *this;
}

ConfigField& ConfigField::max(double bound) {
  max_ = bound;
  return *this;
}

ConfigField& ConfigField::choices(std::vector<std::string> allowed) {
  choices_ = std::move(allowed);
  return *this;
}

ConfigField& ConfigField::max_items(std::size_t count) {
  max_items_ = count;
  return *this;
}

const ConfigSchema::Entry* ConfigSchema::find(std::string_view key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

void ConfigSchema::check_new_key(const std::string& key) const {
  if (key.empty() || key.find('.') != std::string::npos || key.find('=') != std::string::npos) {
    throw std::logic_error("config key '" + key + "' must be non-empty and contain no '.' or '='");
  }
  if (find(key) != nullptr) throw std::logic_error("config key '" + key + "' registered twice");
}

ConfigField& ConfigSchema::add_field(std::string key, FieldTarget target, std::string doc) {
  check_new_key(key);
  auto field = std::make_unique<ConfigField>(key, target, doc);
  ConfigField& ref = *field;
  entries_.push_back(Entry{std::move(key), std::move(doc), std::move(field), nullptr});
  return ref;
}

ConfigSchema& ConfigSchema::add_section(std::string key, std::string doc) {
  check_new_key(key);
  auto child = std::make_unique<ConfigSchema>(path_.empty() ? key : path_ + "." + key);
  ConfigSchema& ref = *child;
  entries_.push_back(Entry{std::move(key), std::move(doc), nullptr, std::move(child)});
  return ref;
}

namespace {

std::string full_key(const ConfigSchema& schema, const std::string& key) {
  return schema.path().empty() ? key : schema.path() + "." + key;
}

std::string format_number(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15) return fmt::format("{}", static_cast<long long>(value));
  return fmt::format("{}", value);
}

// "an integer ≥ 1", "a number in [0, 1]", "one of: a, b": what a field accepts, for messages.
std::string describe_allowed(const ConfigField& field) {
  std::string kind = std::visit(
      [](auto* ptr) -> std::string {
        using T = std::remove_pointer_t<decltype(ptr)>;
        if constexpr (std::is_same_v<T, bool>) return "true or false";
        if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) return "an integer";
        if constexpr (std::is_same_v<T, std::uint64_t>) return "a non-negative integer";
        if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) return "a number";
        if constexpr (std::is_same_v<T, std::string>) return "a string";
        if constexpr (std::is_same_v<T, std::vector<std::string>>) return "a list of strings";
        if constexpr (std::is_same_v<T, std::vector<double>>) return "a list of numbers";
        if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) return "a list of integers";
      },
      field.target());
  if (!field.allowed().empty()) {
    std::string list;
    for (const std::string& choice : field.allowed()) list += (list.empty() ? "" : ", ") + choice;
    return (kind == "a list of strings" ? "a list of: " : "one of: ") + list;
  }
  const auto& lo = field.min_bound();
  const auto& hi = field.max_bound();
  if (lo && hi) {
    return fmt::format("{} in {}{}, {}]", kind, field.min_is_strict() ? "(" : "[", format_number(*lo),
                       format_number(*hi));
  }
  if (lo) return fmt::format("{} {} {}", kind, field.min_is_strict() ? ">" : "≥", format_number(*lo));
  if (hi) return fmt::format("{} ≤ {}", kind, format_number(*hi));
  return kind;
}

// Where a value came from plus the key and text at fault; throws the one-line ConfigError.
struct Site {
  const std::string& where;  ///< "file.yaml:12" or "--set a=b"
  const std::string& key;    ///< dotted key
  const ConfigField& field;

  [[noreturn]] void fail(const std::string& value_text) const {
    throw ConfigError(
        fmt::format("{}: {} = {}: expected {} ({})", where, key, value_text, describe_allowed(field), field.doc()));
  }
};

void check_range(const Site& site, double value, const std::string& text) {
  const ConfigField& field = site.field;
  if (!std::isfinite(value)) site.fail(text);
  if (field.min_bound()) {
    const double lo = *field.min_bound();
    if (field.min_is_strict() ? !(value > lo) : !(value >= lo)) site.fail(text);
  }
  if (field.max_bound() && !(value <= *field.max_bound())) site.fail(text);
}

// Strings never hold control characters (they end up in file names, CSV headers and messages).
void check_text(const Site& site, const std::string& value) {
  if (has_control_characters(value)) {
    throw ConfigError(
        fmt::format("{}: {} = '{}': contains a control character; remove it", site.where, site.key, printable(value)));
  }
}

void check_choice(const Site& site, const std::string& value) {
  const auto& allowed = site.field.allowed();
  if (allowed.empty() || std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  const std::string hint = closest_match(value, allowed);
  if (!hint.empty()) {
    throw ConfigError(fmt::format("{}: {} = '{}': did you mean '{}'? expected {}", site.where, site.key, value, hint,
                                  describe_allowed(site.field)));
  }
  site.fail("'" + value + "'");
}

template <class Int>
Int parse_integer(const Site& site, const std::string& text) {
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  if (text.empty()) site.fail("''");
  if constexpr (std::is_unsigned_v<Int>) {
    if (text[0] == '-') site.fail(text);
    unsigned long long value = 0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) site.fail(text);
    if (ec != std::errc() || ptr != end) site.fail("'" + text + "'");
    if (value > std::numeric_limits<Int>::max()) site.fail(text);
    check_range(site, static_cast<double>(value), text);
    return static_cast<Int>(value);
  } else {
    long long value = 0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) site.fail(text);
    if (ec != std::errc() || ptr != end) site.fail("'" + text + "'");
    if (value < std::numeric_limits<Int>::min() || value > std::numeric_limits<Int>::max()) site.fail(text);
    check_range(site, static_cast<double>(value), text);
    return static_cast<Int>(value);
  }
}

double parse_real(const Site& site, const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || text.empty()) site.fail("'" + text + "'");
  check_range(site, value, text);
  return value;
}

bool parse_bool(const Site& site, const std::string& text) {
  if (text == "true" || text == "True" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "False" || text == "no" || text == "off") return false;
  site.fail("'" + text + "'");
}

const std::string& scalar_of(const Site& site, const YAML::Node& node) {
  if (!node.IsScalar()) site.fail(node.IsNull() ? "(nothing)" : node.IsSequence() ? "(a list)" : "(a mapping)");
  return node.Scalar();
}

// Parses `node` into the field's target; the target is written only when the whole value is valid.
void assign(const Site& site, const YAML::Node& node) {
  std::visit(
      [&](auto* ptr) {
        using T = std::remove_pointer_t<decltype(ptr)>;
        if constexpr (std::is_same_v<T, bool>) {
          *ptr = parse_bool(site, scalar_of(site, node));
        } else if constexpr (std::is_integral_v<T>) {
          *ptr = parse_integer<T>(site, scalar_of(site, node));
        } else if constexpr (std::is_floating_point_v<T>) {
          const std::string& text = scalar_of(site, node);
          const double value = parse_real(site, text);
          if (std::is_same_v<T, float> && std::abs(value) > std::numeric_limits<float>::max()) site.fail(text);
          *ptr = static_cast<T>(value);
        } else if constexpr (std::is_same_v<T, std::string>) {
          const std::string& text = scalar_of(site, node);
          check_text(site, text);
          check_choice(site, text);
          *ptr = text;
        } else {
          if (!node.IsSequence()) site.fail(node.IsScalar() ? "'" + node.Scalar() + "'" : "(not a list)");
          if (node.size() > site.field.max_item_count()) {
            throw ConfigError(fmt::format("{}: {}: a list of {} items; at most {} are allowed ({})", site.where,
                                          site.key, node.size(), site.field.max_item_count(), site.field.doc()));
          }
          T parsed;
          for (const YAML::Node& item : node) {
            const std::string& text = scalar_of(site, item);
            if constexpr (std::is_same_v<T, std::vector<std::string>>) {
              check_text(site, text);
              check_choice(site, text);
              parsed.push_back(text);
            } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
              parsed.push_back(parse_integer<std::int64_t>(site, text));
            } else {
              parsed.push_back(parse_real(site, text));
            }
          }
          *ptr = std::move(parsed);
        }
      },
      site.field.target());
  const_cast<ConfigField&>(site.field).mark_assigned(site.where);
}

std::vector<std::string> keys_of(const ConfigSchema& schema) {
  std::vector<std::string> keys;
  for (const auto& entry : schema.entries()) keys.push_back(entry.key);
  return keys;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : ", ") + word;
  return out;
}

// Every value's dotted key below `schema`, in schema order.
void collect_leaves(const ConfigSchema& schema, std::vector<std::string>& out) {
  for (const auto& entry : schema.entries()) {
    if (entry.section) {
      collect_leaves(*entry.section, out);
    } else {
      out.push_back(full_key(schema, entry.key));
    }
  }
}

// For a key unknown at the top level: the dotted keys of sections whose last part is `key` ("lr": "dqn.lr,
// ac.lr"), or "".
std::string leaves_named(const ConfigSchema& schema, const std::string& key) {
  std::vector<std::string> leaves;
  collect_leaves(schema, leaves);
  std::vector<std::string> named;
  for (const std::string& leaf : leaves) {
    const std::size_t dot = leaf.rfind('.');
    if (dot != std::string::npos && leaf.substr(dot + 1) == key) named.push_back("'" + leaf + "'");
  }
  if (named.size() > 4) named.resize(4);
  std::string out;
  for (std::size_t i = 0; i < named.size(); ++i)
    out += (i == 0 ? "" : i + 1 == named.size() ? " or " : ", ") + named[i];
  return out;
}

[[noreturn]] void fail_unknown_key(const std::string& where, const ConfigSchema& schema, const std::string& key) {
  const std::vector<std::string> keys = keys_of(schema);
  const std::string close = closest_match(key, keys);
  std::string hint = close.empty() ? "" : "'" + full_key(schema, close) + "'";
  if (hint.empty() && schema.path().empty()) hint = leaves_named(schema, key);  // a section's key, unprefixed
  const std::string scope = schema.path().empty() ? "at the top level" : "in '" + schema.path() + "'";
  const std::string shown = printable(std::string_view(key).substr(0, 100)) + (key.size() > 100 ? "..." : "");
  throw ConfigError(fmt::format("{}: unknown key '{}'{}; allowed {}: {}", where, full_key(schema, shown),
                                hint.empty() ? "" : "; did you mean " + hint + "?", scope, join(keys)));
}

std::string location(const std::string& source, const YAML::Node& node) {
  return fmt::format("{}:{}", source, node.Mark().line + 1);
}

void overlay(const YAML::Node& map, const std::string& source, ConfigSchema& schema) {
  if (map.IsNull()) return;
  if (!map.IsMap()) {
    throw ConfigError(fmt::format("{}: '{}' must be a mapping of keys to values", location(source, map),
                                  schema.path().empty() ? "the document" : schema.path()));
  }
  for (const auto& pair : map) {
    const std::string& key = pair.first.Scalar();  // parse_yaml_document admits only scalar keys
    const std::string where = location(source, pair.first);
    const ConfigSchema::Entry* entry = schema.find(key);
    if (entry == nullptr) fail_unknown_key(where, schema, key);
    if (entry->section) {
      overlay(pair.second, source, *entry->section);
    } else {
      const std::string dotted = full_key(schema, key);
      assign(Site{where, dotted, *entry->field}, pair.second);
    }
  }
}

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string emit_value(const FieldTarget& target) {
  return std::visit(
      [](auto* ptr) -> std::string {
        using T = std::remove_pointer_t<decltype(ptr)>;
        if constexpr (std::is_same_v<T, bool>) {
          return *ptr ? "true" : "false";
        } else if constexpr (std::is_arithmetic_v<T>) {
          return fmt::format("{}", *ptr);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return quote(*ptr);
        } else {
          std::string out = "[";
          for (std::size_t i = 0; i < ptr->size(); ++i) {
            if (i > 0) out += ", ";
            if constexpr (std::is_same_v<T, std::vector<std::string>>) {
              out += quote((*ptr)[i]);
            } else {
              out += fmt::format("{}", (*ptr)[i]);
            }
          }
          return out + "]";
        }
      },
      target);
}

void emit(const ConfigSchema& schema, int indent, bool docs, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& entry : schema.entries()) {
    if (entry.section) {
      out += docs ? fmt::format("{}{}:  # {}\n", pad, entry.key, entry.doc) : fmt::format("{}{}:\n", pad, entry.key);
      emit(*entry.section, indent + 2, docs, out);
    } else {
      const std::string value = emit_value(entry.field->target());
      out += docs ? fmt::format("{}{}: {}  # {}\n", pad, entry.key, value, entry.doc)
                  : fmt::format("{}{}: {}\n", pad, entry.key, value);
    }
  }
}

void collect_assigned(const ConfigSchema& schema, std::vector<AssignedField>& out) {
  for (const auto& entry : schema.entries()) {
    if (entry.section) {
      collect_assigned(*entry.section, out);
    } else if (!entry.field->assigned_from().empty()) {
      out.push_back(AssignedField{full_key(schema, entry.key), entry.field->assigned_from()});
    }
  }
}

void forget(const ConfigSchema& schema) {
  for (const auto& entry : schema.entries()) {
    if (entry.section) {
      forget(*entry.section);
    } else {
      entry.field->mark_assigned("");
    }
  }
}

// Walks `dotted` down the sections of `schema` to the field it names; throws naming `source` if none.
const ConfigSchema::Entry& resolve(ConfigSchema& schema, const std::string& dotted, const std::string& source) {
  ConfigSchema* current = &schema;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const ConfigSchema::Entry* entry = current->find(part);
    if (entry == nullptr) fail_unknown_key(source, *current, part);
    if (dot == std::string::npos) {
      if (entry->section) {
        throw ConfigError(fmt::format("{}: '{}' is a section; set one of its keys: {}", source, dotted,
                                      join(keys_of(*entry->section))));
      }
      return *entry;
    }
    if (!entry->section) {
      throw ConfigError(fmt::format("{}: '{}' is a value, not a section", source, full_key(*current, part)));
    }
    current = entry->section.get();
    start = dot + 1;
  }
}

}  // namespace

void load_yaml_string(const std::string& text, const std::string& source, ConfigSchema& schema) {
  overlay(parse_yaml_document(text, source), source, schema);
}

void load_yaml_node(const YAML::Node& document, const std::string& source, ConfigSchema& schema) {
  overlay(document, source, schema);
}

void load_yaml_file(const std::string& path, ConfigSchema& schema) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw ConfigError(fmt::format("{}: cannot open config file; check the path", path));
  }
  std::string text;
  try {
    text = read_file(path, kMaxConfigFileBytes);
  } catch (const IoError& e) {
    throw ConfigError(fmt::format("{} (a config file)", e.what()));
  }
  load_yaml_string(text, path, schema);
}

void set_field(ConfigSchema& schema, const std::string& dotted_key, const std::string& value,
               const std::string& source) {
  const ConfigSchema::Entry& entry = resolve(schema, dotted_key, source);
  const Site site{source, dotted_key, *entry.field};
  if (std::holds_alternative<std::string*>(entry.field->target())) {
    check_text(site, value);
    check_choice(site, value);  // a string takes the text verbatim, whatever YAML would make of it
    *std::get<std::string*>(entry.field->target()) = value;
    entry.field->mark_assigned(source);
    return;
  }
  YAML::Node node;
  try {
    node = parse_yaml_document(value, source);
  } catch (const ConfigError&) {
    site.fail("'" + printable(value) + "'");
  }
  assign(site, node);
}

void apply_override(ConfigSchema& schema, const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(fmt::format("{}: expected key=value, e.g. --set seed=3", source));
  }
  set_field(schema, assignment.substr(0, eq), assignment.substr(eq + 1), source);
}

std::string to_yaml(const ConfigSchema& schema) {
  std::string out;
  emit(schema, 0, true, out);
  return out;
}

std::string to_plain_yaml(const ConfigSchema& schema) {
  std::string out;
  emit(schema, 0, false, out);
  return out;
}

std::vector<AssignedField> assigned_fields(const ConfigSchema& schema) {
  std::vector<AssignedField> out;
  collect_assigned(schema, out);
  return out;
}

void forget_assignments(ConfigSchema& schema) {
  forget(schema);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and adjacent transpositions cost 1.
  const std::size_t rows = a.size() + 1;
  const std::size_t cols = b.size() + 1;
  std::vector<std::size_t> d(rows * cols);
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * cols + j]; };
  for (std::size_t i = 0; i < rows; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j < cols; ++j) at(0, j) = j;
  for (std::size_t i = 1; i < rows; ++i) {
    for (std::size_t j = 1; j < cols; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(rows - 1, cols - 1);
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  const std::size_t tolerance = std::max<std::size_t>(1, word.size() / 3);
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in length: a candidate too long or short is never within the
    // tolerance, and skipping it keeps a megabyte key from costing a megabyte-square table.
    const std::size_t gap =
        word.size() > candidate.size() ? word.size() - candidate.size() : candidate.size() - word.size();
    if (gap > tolerance) continue;
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best_distance <= tolerance ? best : std::string();
}

}  // namespace ivrl
