#include "core/open_directory.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/text.h"

namespace ivrl {
namespace {

[[noreturn]] void fail_open(const std::string& path, int error) {
  throw IoError(fmt::format("{}: cannot open the directory: {}", printable(path), std::strerror(error)),
                exit_code_for_errno(error));
}

// The directory `name` below `parent_fd` (shown as `path`), made first when missing and `create`; never a link.
int open_component(int parent_fd, const std::string& name, const std::string& path, bool create) {
  if (create && ::mkdirat(parent_fd, name.c_str(), 0755) != 0 && errno != EEXIST) fail_open(path, errno);
  const int fd = ::openat(parent_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) return fd;
  const int error = errno;
  struct stat node {};
  const bool found = ::fstatat(parent_fd, name.c_str(), &node, AT_SYMLINK_NOFOLLOW) == 0;
  if (found && S_ISLNK(node.st_mode)) {
    throw IoError(
        fmt::format("{}: is a symbolic link; nothing is written through a link below the directory "
                    "given: remove it, or give its target itself",
                    printable(path)));
  }
  if (found && !S_ISDIR(node.st_mode)) {
    throw IoError(fmt::format("{}: is not a directory; remove it or choose another directory", printable(path)));
  }
  fail_open(path, error);
}

}  // namespace

OpenDirectory::OpenDirectory(const std::string& base, const std::string& relative, bool create) : path_(base) {
  namespace fs = std::filesystem;
  std::error_code made;
  if (create) fs::create_directories(base, made);  // the base's own path is the user's: links are followed
  fd_ = ::open(base.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) fail_open(base, errno);
  for (const fs::path& part : fs::path(relative)) {
    const std::string name = part.string();
    if (name.empty() || name == ".") continue;
    if (name == ".." || name == "/") {
      ::close(fd_);
      throw IoError(fmt::format("{}: '{}' leaves the directory; give a path below it", printable(relative), name));
    }
    path_ = (fs::path(path_) / name).string();
    int next = -1;
    try {
      next = open_component(fd_, name, path_, create);
    } catch (...) {
      ::close(fd_);
      throw;
    }
    ::close(fd_);
    fd_ = next;
  }
}

OpenDirectory::~OpenDirectory() {
  if (fd_ >= 0) ::close(fd_);
}

OpenDirectory::OpenDirectory(OpenDirectory&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

namespace {

// flock(fd, operation), retried on EINTR: true once held, false when LOCK_NB found it held elsewhere.
bool flock_directory(int fd, int operation, const std::string& path) {
  while (::flock(fd, operation) != 0) {
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK && (operation & LOCK_NB) != 0) return false;
    const int error = errno;
    throw IoError(fmt::format("{}: cannot lock the directory: {}", printable(path), std::strerror(error)),
                  exit_code_for_errno(error));
  }
  return true;
}

}  // namespace

void OpenDirectory::lock_exclusive() const {
  flock_directory(fd_, LOCK_EX, path_);
}

bool OpenDirectory::try_lock_exclusive() const {
  return flock_directory(fd_, LOCK_EX | LOCK_NB, path_);
}

std::string OpenDirectory::file_path(const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
    throw IoError(fmt::format("{}: '{}' is not a file name", printable(path_), printable(name)));
  }
  return (std::filesystem::path(path_) / name).string();
}

OpenDirectory OpenDirectory::create_child(const std::string& name) const {
  const std::string path = (std::filesystem::path(path_) / name).string();
  if (::mkdirat(fd_, name.c_str(), 0755) != 0) {
    const int error = errno;
    if (error == EEXIST) {
      throw IoError(
          fmt::format("{}: appeared while it was being made; another process is writing here", printable(path)));
    }
    fail_open(path, error);
  }
  return OpenDirectory(path, open_component(fd_, name, path, /*create=*/false));
}

void OpenDirectory::write_new_file(const std::string& name, std::string_view content) const {
  write_file_synced_at(fd_, name, file_path(name), content);
}

void OpenDirectory::replace_child(const std::string& staged, const std::string& name) const {
  const std::string path = (std::filesystem::path(path_) / name).string();
  if (::renameat2(fd_, staged.c_str(), fd_, name.c_str(), RENAME_EXCHANGE) == 0) {
    ::fsync(fd_);
    remove_tree(staged);  // the old contents, now at `staged`
    return;
  }
  if (errno != ENOENT || ::renameat(fd_, staged.c_str(), fd_, name.c_str()) != 0) {
    const int error = errno;
    throw IoError(
        fmt::format("{}: cannot replace with {}: {}", printable(path), printable(staged), std::strerror(error)),
        exit_code_for_errno(error));
  }
  ::fsync(fd_);
}

namespace {

// remove_tree below `parent_fd`; `depth` bounds the recursion (a checkpoint is one level deep).
void remove_tree_at(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || (errno != EISDIR && errno != EPERM) || depth > 64) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  DIR* dir = ::fdopendir(fd);
  if (dir == nullptr) {
    ::close(fd);
    return;
  }
  std::vector<std::string> entries;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string entry_name = entry->d_name;
    if (entry_name != "." && entry_name != "..") entries.push_back(entry_name);
  }
  for (const std::string& entry : entries) remove_tree_at(::dirfd(dir), entry.c_str(), depth + 1);
  ::closedir(dir);  // closes fd
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

}  // namespace

void OpenDirectory::remove_tree(const std::string& name) const {
  remove_tree_at(fd_, name.c_str(), 0);
}

void OpenDirectory::write_file_atomic(const std::string& name, std::string_view content) const {
  write_file_atomic_at(fd_, name, file_path(name), content);
  ::fsync(fd_);  // the rename is durable
}

}  // namespace ivrl
