#include "core/run_dir.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/text.h"

namespace ivrl {

namespace fs = std::filesystem;

namespace {

bool is_empty_directory(const std::string& path) {
  std::error_code error;
  return fs::is_empty(path, error) && !error;
}

// The pid another process wrote into the marker, or "" if none can be read.
std::string holder_of(int fd) {
  char text[64] = {};
  const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
  if (n <= 0) return "";
  const std::string content(text, static_cast<std::size_t>(n));
  const std::size_t at = content.find("pid ");
  if (at == std::string::npos) return "";
  const std::size_t end = content.find('\n', at);
  return content.substr(at + 4, end == std::string::npos ? std::string::npos : end - at - 4);
}

// Records this process in the locked marker (best effort: the lock, not the text, is what excludes).
void write_holder(int fd) {
  const std::string text = fmt::format("ivrl run directory\npid {}\n", ::getpid());
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
  }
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
  const int fd = ::open(marker.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    const int e = errno;
    throw IoError(fmt::format("{}: cannot open the run directory's marker: {}", marker, std::strerror(e)),
                  exit_code_for_errno(e));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    const std::string holder = holder_of(fd);
    ::close(fd);
    if (e == EWOULDBLOCK) {
      throw IoError(
          fmt::format("{}: another ivrl-train{} is training in this run directory; wait for it to end "
                      "or choose another --run-dir",
                      path, holder.empty() ? "" : " (pid " + holder + ")"));
    }
    throw IoError(fmt::format("{}: cannot lock the run directory: {}", marker, std::strerror(e)), kExitFailure);
  }
  write_holder(fd);
  return RunDir(path, fd);
}

RunDir::RunDir(RunDir&& other) noexcept : path_(std::move(other.path_)), lock_fd_(other.lock_fd_) {
  other.lock_fd_ = -1;
}

RunDir::~RunDir() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
}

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
