#include "core/host_name.h"

#include <unistd.h>

#include <algorithm>

namespace ivrl {

std::string host_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) != 0 || host[0] == '\0') return "localhost";
  std::string name(host);
  name.resize(std::min<std::size_t>(name.size(), 64));
  for (char& c : name) {
    const bool safe =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    if (!safe) c = '_';
  }
  return name;
}

}  // namespace ivrl
