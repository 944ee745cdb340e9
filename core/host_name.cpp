#include "core/host_name.h"

#include <unistd.h>

#include <fmt/format.h>

#include "core/crc32c.h"

namespace ivrl {

std::string host_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) != 0 || host[0] == '\0') return "localhost";
  const std::string raw(host);
  std::string name = raw;
  for (char& c : name) {
    const bool safe =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    if (!safe) c = '_';
  }
  if (name == raw && name.size() <= 64) return name;
  // Shortened or changed: the checksum of the whole name keeps two such hosts apart.
  return fmt::format("{}-{:08x}", name.substr(0, 55), crc32c(raw));
}

}  // namespace ivrl
