#include "core/files.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "core/error.h"
#include "core/text.h"

namespace ivrl {

namespace {

// Reads `fd` (named `path` in errors) into `text` until end of file or `limit` bytes. With `grow`, `text` grows
// as needed and one byte past `limit` is tried: returns false when it was there. Without, reads at most
// text.size() bytes (a file that grows meanwhile is cut there) and returns true.
bool read_up_to(int fd, const std::string& path, std::size_t limit, bool grow, std::string& text) {
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (!grow || text.size() > limit) break;
      text.resize(std::min(limit + 1, std::max<std::size_t>(got * 2, 4096)));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw IoError(fmt::format("{}: read failed: {}", path, std::strerror(error)), exit_code_for_errno(error));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(std::min(got, limit));
  return got <= limit;
}

}  // namespace

std::string read_file(const std::string& path, std::size_t max_bytes) {
  // Opened without blocking (a FIFO would wait for a writer) and checked with fstat before any read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int error = errno;
    throw IoError(fmt::format("{}: cannot open for reading: {}", path, std::strerror(error)),
                  exit_code_for_errno(error));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw IoError(fmt::format("{}: is not a regular file ({}); give a file", path,
                              S_ISDIR(info.st_mode) ? "a directory" : "a device, FIFO or socket"));
  }
  if (static_cast<std::uint64_t>(info.st_size) > max_bytes) {
    ::close(fd);
    throw IoError(
        fmt::format("{}: is {} bytes, more than the {} allowed for this file", path, info.st_size, max_bytes));
  }
  // A file of size 0 may be a kernel one (/proc, /sys, cgroupfs report no size): read it to its end, up to
  // the limit. Any other file is read up to the size fstat gave (one that grows meanwhile is cut there).
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  const bool whole = read_up_to(fd, path, max_bytes, /*grow=*/info.st_size == 0, text);
  ::close(fd);
  if (!whole) throw IoError(fmt::format("{}: holds more than the {} bytes allowed for this file", path, max_bytes));
  return text;
}

namespace {

// Removes the temporary `tmp` (in directory `dir_fd`, or a path with AT_FDCWD) and throws naming `path`.
[[noreturn]] void fail_write(const std::string& path, int dir_fd, const std::string& tmp, int fd, int error) {
  if (fd >= 0) ::close(fd);
  ::unlinkat(dir_fd, tmp.c_str(), 0);
  throw IoError(
      fmt::format("{}: cannot write: {}{}", path, std::strerror(error), write_failure_fix(error, /*resumable=*/false)),
      exit_code_for_errno(error));
}

// Writes `content` to the new file `tmp` (in directory `dir_fd`) and fsyncs it; on failure removes `tmp` and
// throws naming `path`. Returns false, writing nothing, when `tmp` already exists: the file is created
// exclusively and never through a symbolic link, so a file or link planted at that name (in a directory
// another user can write) cannot redirect the write.
bool write_synced(const std::string& path, int dir_fd, const std::string& tmp, std::string_view content) {
  const int fd = ::openat(dir_fd, tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0 && errno == EEXIST) return false;
  if (fd < 0) fail_write(path, dir_fd, tmp, -1, errno);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_write(path, dir_fd, tmp, fd, errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail_write(path, dir_fd, tmp, fd, errno);
  if (::close(fd) != 0) fail_write(path, dir_fd, tmp, -1, errno);
  return true;
}

// Replaces `name` (in directory `dir_fd`; messages say `path`) through a fresh temporary beside it.
void replace_atomically(const std::string& path, int dir_fd, const std::string& name, std::string_view content) {
  // A rename would replace a device node, FIFO or socket itself (as root, /dev/null with a regular file).
  struct stat node {};
  if (::fstatat(dir_fd, name.c_str(), &node, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(node.st_mode) &&
      !S_ISLNK(node.st_mode)) {
    throw IoError(fmt::format("{}: is {}, not a regular file; give a file name", path,
                              S_ISDIR(node.st_mode) ? "a directory" : "a device, FIFO or socket"));
  }
  // The temporary's name ends in a random number; a name already taken (a killed writer's leftover, or a
  // planted link) is skipped, never written through.
  std::random_device random;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string tmp = fmt::format("{}.tmp-{}-{:08x}", name, ::getpid(), random());
    if (!write_synced(path, dir_fd, tmp, content)) continue;
    if (::renameat(dir_fd, tmp.c_str(), dir_fd, name.c_str()) != 0) fail_write(path, dir_fd, tmp, -1, errno);
    return;
  }
  throw IoError(
      fmt::format("{}: cannot write: 16 temporary names beside it are taken; remove the {}.tmp-* files", path, path));
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view content) {
  replace_atomically(path, AT_FDCWD, path, content);
}

void write_file_atomic_at(int dir_fd, const std::string& name, const std::string& path, std::string_view content) {
  replace_atomically(path, dir_fd, name, content);
}

void write_file_synced(const std::string& path, std::string_view content) {
  if (!write_synced(path, AT_FDCWD, path, content)) {
    throw IoError(fmt::format("{}: exists already; a new file was expected here", path));
  }
}

void write_file_synced_at(int dir_fd, const std::string& name, const std::string& path, std::string_view content) {
  if (!write_synced(path, dir_fd, name, content)) {
    throw IoError(fmt::format("{}: exists already; a new file was expected here", path));
  }
}

std::FILE* open_for_appending(const std::string& path, bool binary) {
  // Without blocking (a FIFO would wait for a reader) and without following a link; then checked with fstat.
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd < 0) {
    const int error = errno;
    if (error == ELOOP) {
      throw IoError(
          fmt::format("{}: is a symbolic link; a run writes only files of its own, never through a link: "
                      "put the file itself there or choose a new --run-dir",
                      path));
    }
    throw IoError(fmt::format("{}: cannot open for appending: {}", path, std::strerror(error)),
                  exit_code_for_errno(error));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw IoError(fmt::format("{}: is not a regular file; remove it or choose a new --run-dir", path));
  }
  ::fcntl(fd, F_SETFL, O_WRONLY | O_APPEND);  // blocking writes from here on
  std::FILE* file = ::fdopen(fd, binary ? "ab" : "a");
  if (file == nullptr) {
    const int error = errno;
    ::close(fd);
    throw IoError(fmt::format("{}: cannot open for appending: {}", path, std::strerror(error)),
                  exit_code_for_errno(error));
  }
  return file;
}

void check_output_path(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const std::string shown = printable(path);
  if (has_control_characters(path)) throw IoError(fmt::format("{} {}: contains a control character", flag, shown));
  // The temporary written first is named after the file, with up to 32 more bytes (NAME_MAX is 255).
  if (fs::path(path).filename().string().size() > kMaxOutputNameBytes) {
    throw IoError(fmt::format("{} {}: the file name is longer than {} bytes; choose a shorter one", flag, shown,
                              kMaxOutputNameBytes));
  }
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw IoError(fmt::format("{} {}: is a directory; give a file name", flag, shown));
  }
  const fs::file_type node = fs::symlink_status(path, error).type();
  if (node == fs::file_type::symlink) {  // e.g. /dev/stdout: the link would be replaced, or written through
    throw IoError(fmt::format("{} {}: is a symbolic link; give the path of a regular file", flag, shown));
  }
  if (node != fs::file_type::not_found && node != fs::file_type::none && node != fs::file_type::regular) {
    throw IoError(fmt::format("{} {}: is a device, FIFO or socket, not a regular file; give a file name", flag, shown));
  }
  const fs::path folder = fs::absolute(path, error).parent_path();
  if (!fs::is_directory(folder, error)) {
    throw IoError(fmt::format("{} {}: directory {} does not exist", flag, shown, printable(folder.string())));
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw IoError(fmt::format("{} {}: directory {} is not writable", flag, shown, printable(folder.string())));
  }
  if (fs::exists(path, error) && ::access(path.c_str(), W_OK) != 0) {
    throw IoError(fmt::format("{} {}: the file exists and is read-only", flag, shown));
  }
}

StagedFile::StagedFile(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::random_device random;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path name = target.parent_path() / fmt::format(".{}.tmp-{}-{:08x}{}", target.stem().string(), ::getpid(),
                                                             random(), target.extension().string());
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      temp_ = name.string();
      return;
    }
    if (errno != EEXIST) {
      const int e = errno;
      throw IoError(fmt::format("{}: cannot create a file beside it: {}", path, std::strerror(e)),
                    exit_code_for_errno(e));
    }
  }
  throw IoError(fmt::format("{}: cannot write: 16 temporary names beside it are taken", path));
}

StagedFile::~StagedFile() {
  if (!committed_) ::unlink(temp_.c_str());
}

void StagedFile::commit() {
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    throw IoError(fmt::format("{}: cannot put the finished file in place: {}", path_, std::strerror(e)),
                  exit_code_for_errno(e));
  }
  committed_ = true;
}

void check_distinct_outputs(const std::string& json, const std::string& video) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::weakly_canonical(fs::absolute(json, error), error) ==
      fs::weakly_canonical(fs::absolute(video, error), error)) {
    throw IoError(
        fmt::format("--json {} and --video {}: the same file, so one would replace the other; give "
                    "two names",
                    printable(json), printable(video)));
  }
}

void check_not_an_input(const std::string& path, const std::string& flag, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path out = fs::weakly_canonical(fs::absolute(path, error), error);
  for (const std::string& input : inputs) {
    std::error_code missing;
    const fs::path in = fs::canonical(input, missing);
    if (missing) continue;
    const bool inside =
        fs::is_directory(in, missing) && std::mismatch(in.begin(), in.end(), out.begin(), out.end()).first == in.end();
    if (out == in || inside) {
      throw IoError(fmt::format("{} {}: would overwrite {}, which this command reads; choose another file", flag,
                                printable(path), printable(input)));
    }
  }
}

}  // namespace ivrl
