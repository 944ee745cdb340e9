#pragma once
// Text checks and escapes for what comes from users and files: messages never echo control characters raw,
// and names that become file names, CSV columns or paths are plain identifiers.

#include <string>
#include <string_view>

namespace ivrl {

/// `text` with every control character (and DEL) written as an escape (\n, \t, \xNN), so a message stays one
/// line and cannot move the terminal's cursor.
std::string printable(std::string_view text);

/// True when `text` holds a control character or DEL.
bool has_control_characters(std::string_view text);

/// True when `name` is 1 to `max_length` characters of [A-Za-z0-9_.-], starting with a letter or digit: safe
/// as one path component, a CSV column and a YAML scalar.
bool is_safe_name(std::string_view name, std::size_t max_length = 64);

}  // namespace ivrl
