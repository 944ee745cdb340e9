#include "core/text.h"

#include <fmt/format.h>

namespace ivrl {

namespace {
bool is_control(unsigned char c) {
  return c < 0x20 || c == 0x7f;
}
}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (!is_control(c)) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      out += fmt::format("\\x{:02x}", c);
    }
  }
  return out;
}

bool has_control_characters(std::string_view text) {
  for (const char ch : text) {
    if (is_control(static_cast<unsigned char>(ch))) return true;
  }
  return false;
}

bool is_safe_name(std::string_view name, std::size_t max_length) {
  if (name.empty() || name.size() > max_length) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (i == 0 ? !alnum : !(alnum || c == '_' || c == '.' || c == '-')) return false;
  }
  return true;
}

}  // namespace ivrl
