#include "core/lock_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace ivrl {

namespace {

// The pid the holder wrote into the file, or "" if none can be read.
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

// Records this process in the locked file (best effort).
void write_holder(int fd, const std::string& title) {
  const std::string text = fmt::format("{}\npid {}\n", title, ::getpid());
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
  }
}

bool is_regular(int fd) {
  struct stat info {};
  return ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
}

// True when `fd` is the file that `path` names now (not removed, not replaced).
bool names_file(int fd, const std::string& path) {
  struct stat held {
  }, now{};
  return ::fstat(fd, &held) == 0 && held.st_nlink > 0 && ::lstat(path.c_str(), &now) == 0 &&
         held.st_dev == now.st_dev && held.st_ino == now.st_ino;
}

// One try of LockFile::try_lock: the locked descriptor, nothing when another holds the lock, or -1 when the
// file was removed or replaced between our open and our lock.
std::optional<int> lock_path_once(const std::string& path, const std::string& title, const std::string& what,
                                  std::string* holder) {
  // Non-blocking, so a FIFO planted at `path` is refused instead of hanging the open.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd < 0) {
    const int e = errno;
    throw IoError(fmt::format("{}: cannot open the {}: {}", path, what, std::strerror(e)), exit_code_for_errno(e));
  }
  if (!is_regular(fd)) {
    ::close(fd);
    throw IoError(fmt::format("{}: the {} is not a regular file; remove it", path, what));
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0 && info.st_nlink > 1) {  // a hard link: writing the holder would change another file
    ::close(fd);
    throw IoError(fmt::format("{}: the {} is a hard link to another file ({} names); remove it", path, what,
                              static_cast<unsigned long>(info.st_nlink)));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    if (holder != nullptr) *holder = holder_of(fd);
    ::close(fd);
    if (e == EWOULDBLOCK) return std::nullopt;
    throw IoError(fmt::format("{}: cannot lock the {}: {}", path, what, std::strerror(e)), kExitFailure);
  }
  // The holder before us may have removed the file while we opened it (a run's claim is removed on release):
  // a lock on that inode guards nothing.
  if (!names_file(fd, path)) {
    ::close(fd);
    return -1;
  }
  write_holder(fd, title);
  return fd;
}

}  // namespace

std::optional<LockFile> LockFile::try_lock(const std::string& path, const std::string& title, const std::string& what,
                                           std::string* holder) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const std::optional<int> fd = lock_path_once(path, title, what, holder);
    if (!fd) return std::nullopt;
    if (*fd >= 0) return LockFile(*fd);
  }
  throw IoError(fmt::format("{}: the {} was removed or replaced 8 times while being locked; is another process "
                            "deleting it? Rerun once it stops",
                            path, what),
                kExitFailure);
}

bool LockFile::held_by_another(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  if (!is_regular(fd)) {
    ::close(fd);
    return false;
  }
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases a lock this call took
  return held;
}

bool LockFile::is_at(const std::string& path) const {
  return names_file(fd_, path);
}

LockFile::LockFile(LockFile&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

LockFile::~LockFile() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace ivrl
