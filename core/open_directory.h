#pragma once
// A directory held open by descriptor and reached from a base directory one component at a time without
// following symbolic links, so a link planted below the base, before or while a long job runs, cannot
// redirect what is written there; files inside it are replaced atomically through the descriptor.

#include <string>
#include <string_view>
#include <utility>

namespace ivrl {

class OpenDirectory {
 public:
  /// Opens `base`/`relative`: `base` as given (links followed: the user's own choice), then each component of
  /// `relative` (no "..") with O_NOFOLLOW, creating missing ones (mode 0755) when `create`. Throws IoError
  /// (exit 2) naming the component that is a symbolic link, not a directory, or missing (without `create`),
  /// or the OS's reason.
  OpenDirectory(const std::string& base, const std::string& relative, bool create);
  ~OpenDirectory();
  OpenDirectory(OpenDirectory&& other) noexcept;
  OpenDirectory& operator=(OpenDirectory&&) = delete;
  OpenDirectory(const OpenDirectory&) = delete;
  OpenDirectory& operator=(const OpenDirectory&) = delete;

  /// The path it was opened as (for messages).
  const std::string& path() const { return path_; }

  /// Takes an exclusive flock on the directory itself (no lock file is left in it), waiting for another
  /// process that holds it; released when this object is destroyed. Throws IoError.
  void lock_exclusive() const;
  /// The same without waiting: false when another open of the directory holds it.
  bool try_lock_exclusive() const;

  /// The new directory `name` inside this one, made here (mode 0755) and opened without following a link.
  /// Throws IoError when `name` exists already (another process is writing here) or cannot be made.
  OpenDirectory create_child(const std::string& name) const;

  /// Writes `content` to `name`, a new file in this directory (created exclusively, never through a link),
  /// and flushes it to disk. Throws IoError naming the path, also when it exists already.
  void write_new_file(const std::string& name, std::string_view content) const;

  /// Puts directory `staged` (in this directory) at `name` atomically: exchanged in one step with an existing
  /// `name` (renameat2 RENAME_EXCHANGE), whose old contents are then removed, or renamed when `name` does not
  /// exist; then flushes this directory. Throws IoError.
  void replace_child(const std::string& staged, const std::string& name) const;

  /// Removes the entry `name` of this directory and, when it is a directory, everything in it, never
  /// following a link (a link is removed, its target left alone). A missing `name` is no error; others are
  /// ignored (best effort: cleaning up after a failure).
  void remove_tree(const std::string& name) const;

  /// Replaces the file `name` in this directory with `content` atomically (core/files.h's write_file_atomic,
  /// through the descriptor): a temporary created exclusively, flushed, then renamed over `name`. A `name`
  /// that is a directory, device, FIFO or socket is refused; a symbolic link is replaced, its target left alone.
  void write_file_atomic(const std::string& name, std::string_view content) const;

 private:
  OpenDirectory(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  /// The path of file `name` in this directory, for messages; throws IoError unless `name` is one file name.
  std::string file_path(const std::string& name) const;

  std::string path_;
  int fd_ = -1;
};

}  // namespace ivrl
