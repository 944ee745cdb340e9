#include "core/run_dir.h"

#include <limits.h>

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/error.h"
#include "core/lock_file.h"
#include "core/text.h"

namespace ivrl {

namespace fs = std::filesystem;

namespace {

bool is_empty_directory(const std::string& path) {
  std::error_code error;
  return fs::is_empty(path, error) && !error;
}

}  // namespace

void RunDir::check_path(const std::string& path) {
  if (path.empty()) throw IoError("run directory: the path is empty; pass --run-dir DIR");
  if (has_control_characters(path)) {
    throw IoError(fmt::format("--run-dir {}: contains a control character; choose another name", printable(path)));
  }
  if (path.size() >= PATH_MAX) {
    throw IoError(fmt::format("--run-dir: a path of {} bytes; at most {} are allowed", path.size(), PATH_MAX - 1));
  }
  for (const auto& part : fs::path(path)) {
    if (part.string().size() > NAME_MAX) {
      throw IoError(fmt::format("--run-dir {}...: a name of {} bytes; at most {} are allowed per directory name",
                                path.substr(0, 40), part.string().size(), NAME_MAX));
    }
  }
}

RunDir RunDir::claim(const std::string& path) {
  check_path(path);
  std::error_code error;
  const bool existed = fs::exists(path, error);
  if (existed && !fs::is_directory(path)) {
    throw IoError(fmt::format("{}: exists and is not a directory; choose another --run-dir", path));
  }
  const std::string marker = (fs::path(path) / kMarker).string();
  if (existed && !fs::exists(fs::symlink_status(marker)) && !is_empty_directory(path)) {
    throw IoError(
        fmt::format("{}: is not empty and is not an ivrl run directory (it has no {}); choose a new or "
                    "empty --run-dir (a run from before ivrl 0.2: 'touch {}' adopts it)",
                    path, kMarker, marker));
  }
  if (!existed) {
    fs::create_directories(path, error);
    if (error) {
      throw IoError(fmt::format("{}: cannot create run directory: {}", path, error.message()),
                    exit_code_for_errno(error.value()));
    }
  }
  std::string holder;
  std::optional<LockFile> lock = LockFile::try_lock(marker, "ivrl run directory", "run directory's marker", &holder);
  if (!lock) {
    throw IoError(
        fmt::format("{}: another ivrl-train{} is training in this run directory; wait for it to end "
                    "or choose another --run-dir",
                    path, holder.empty() ? "" : " (pid " + holder + ")"));
  }
  return RunDir(path, std::move(*lock));
}

bool RunDir::busy(const std::string& path) {
  return LockFile::held_by_another((fs::path(path) / kMarker).string());
}

RunDir::RunDir(RunDir&& other) noexcept = default;

RunDir::~RunDir() = default;  // the lock goes with it

std::string RunDir::file(std::string_view name) const {
  return (fs::path(path_) / std::string(name)).string();
}

bool RunDir::has(std::string_view name) const {
  return fs::exists(fs::symlink_status(file(name)));
}

std::vector<std::string> RunDir::contents() const {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(path_)) {
    const std::string name = entry.path().filename().string();
    if (name != kMarker) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace ivrl
