#pragma once
// An exclusive advisory lock (flock) on a file that names its holder: what keeps two processes out of one
// run directory or one sweep root. The lock, not the text, is what excludes; the file records the holder's
// pid so that a refusal can name it. The descriptor is close-on-exec, so child processes never inherit it.

#include <optional>
#include <string>

namespace ivrl {

class LockFile {
 public:
  /// Opens `path` (created 0644 when missing; a symlink is refused) and locks it without waiting. Returns
  /// nothing when another process holds the lock, then `*holder` (if given) is its recorded pid or "".
  /// On success the file is rewritten as "`title`\npid <this pid>\n". Throws IoError "path: cannot open
  /// the `what`: reason" (exit 1, or 2 for a path that is not ours to open) when it cannot be opened or locked.
  static std::optional<LockFile> try_lock(const std::string& path, const std::string& title, const std::string& what,
                                          std::string* holder = nullptr);
  /// True when another process holds the lock on `path` now (false when the file does not exist).
  static bool held_by_another(const std::string& path);

  /// True while the locked file is still linked at `path`: false once it was deleted, or moved away and
  /// `path` now names another file (the directory holding it was removed or replaced).
  bool is_at(const std::string& path) const;

  LockFile(LockFile&& other) noexcept;
  LockFile& operator=(LockFile&&) = delete;
  LockFile(const LockFile&) = delete;
  LockFile& operator=(const LockFile&) = delete;
  ~LockFile();  ///< releases the lock

 private:
  explicit LockFile(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace ivrl
