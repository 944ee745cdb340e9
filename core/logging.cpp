#include "core/logging.h"

namespace ivrl {

namespace {
std::string_view level_name(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "?";
}
}  // namespace

void Logger::write(LogLevel level, std::string_view message) {
  if (!enabled(level)) return;
  fmt::print(out_, "ivrl {}: {}\n", level_name(level), message);
  std::fflush(out_);
}

}  // namespace ivrl
