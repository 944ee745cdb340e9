#include "core/run_dir.h"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace ivrl {

RunDir RunDir::open(const std::string& path) {
  if (path.empty()) throw IoError("run directory: the path is empty; pass --run-dir DIR");
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw IoError(fmt::format("{}: cannot create run directory: {}", path, error.message()));
  if (!std::filesystem::is_directory(path)) {
    throw IoError(fmt::format("{}: exists and is not a directory; choose another --run-dir", path));
  }
  return RunDir(path);
}

std::string RunDir::file(std::string_view name) const {
  return (std::filesystem::path(path_) / std::string(name)).string();
}

bool RunDir::has(std::string_view name) const {
  return std::filesystem::exists(file(name));
}

}  // namespace ivrl
