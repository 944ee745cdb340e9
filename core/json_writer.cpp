#include "core/json_writer.h"

#include <fmt/format.h>

#include <cmath>

#include "core/files.h"

namespace ivrl {

std::string json_quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<int>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

JsonObject& JsonObject::add(const std::string& key, double value) {
  items_.emplace_back(key, std::isfinite(value) ? fmt::format("{}", value) : std::string("null"));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  items_.emplace_back(key, json_quote(value));
  return *this;
}

std::string JsonObject::dump() const {
  std::string out = "{\n";
  for (std::size_t i = 0; i < items_.size(); ++i) {
    out += fmt::format("  {}: {}{}\n", json_quote(items_[i].first), items_[i].second, i + 1 < items_.size() ? "," : "");
  }
  return out + "}\n";
}

void JsonObject::write(const std::string& path) const {
  write_file_atomic(path, dump());
}

}  // namespace ivrl
