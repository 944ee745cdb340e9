#pragma once
// Whole-file reads and crash-safe writes. Errors are IoError naming the path and the OS's reason.

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace ivrl {

/// The largest file read_file reads unless told otherwise (configs, scenarios, metadata, CSV logs).
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;

/// The contents of the regular file `path`, at most `max_bytes` long. Throws IoError (exit 2) naming the
/// path if it is missing, unreadable, not a regular file (a directory, a device such as /dev/zero, a FIFO)
/// or larger than `max_bytes`; the size is checked before anything is allocated.
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

/// Replaces `path` with `content` atomically: writes `path.tmp-<pid>-<random>` in the same directory (created
/// exclusively, never through a symbolic link), flushes it to disk, then renames it over `path`. A crash or a full disk
/// leaves either the old file or the new one, never a mix; on failure the temporary is removed and IoError is thrown
/// (exit 1 for a full disk or an I/O error, 2 for a path that cannot be written). A `path` that is a directory, device,
/// FIFO or socket is refused (exit 2) rather than replaced; a symbolic link is replaced by the file, its target left
/// alone.
void write_file_atomic(const std::string& path, std::string_view content);

/// write_file_atomic for the file `name` (no '/') in the directory open as `dir_fd` (core/open_directory.h),
/// whatever that directory's path has become since; messages name `path`, the file as the user knows it.
void write_file_atomic_at(int dir_fd, const std::string& name, const std::string& path, std::string_view content);

/// write_file_synced for the new file `name` in the directory open as `dir_fd`; messages name `path`.
void write_file_synced_at(int dir_fd, const std::string& name, const std::string& path, std::string_view content);

/// Writes `content` to `path`, a new file (created exclusively, never through a symbolic link), and flushes it
/// to disk. Throws IoError naming the path, also when it exists already.
void write_file_synced(const std::string& path, std::string_view content);

/// Opens the regular file `path` for appending, creating it (mode 0644) when missing, never through a symbolic
/// link; `binary` selects the "ab" stream mode. Throws IoError naming the path (exit 2) when it is a symbolic
/// link, a directory, device, FIFO or socket, or cannot be opened.
std::FILE* open_for_appending(const std::string& path, bool binary);

/// The longest output file name (bytes) check_output_path accepts: its temporary adds up to 32 to NAME_MAX's 255.
inline constexpr std::size_t kMaxOutputNameBytes = 223;

/// Throws IoError (exit 2) naming `flag` unless an output file can be written at `path`: no control
/// characters, not a directory, symbolic link, device, FIFO or socket, its folder exists and is writable, an existing
/// file is writable. Tools call it before doing any work, so a bad output path is reported at once rather than after a
/// long run.
void check_output_path(const std::string& path, const std::string& flag);

/// A new file made by a writer that takes a path (a video encoder): it writes `temp()`, a name beside `path`
/// (.NAME.tmp-PID-RANDOM.EXT, the extension kept for writers that choose a format by it) created empty and
/// exclusively, so never a link; commit() renames it to `path`. Destroyed before commit(), it removes the
/// temporary: a failed or interrupted writer leaves no half-written file under the final name.
class StagedFile {
 public:
  /// Throws IoError naming `path` when no temporary can be created beside it.
  explicit StagedFile(const std::string& path);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  const std::string& temp() const { return temp_; }
  /// Puts the finished temporary at the final path (replacing a file there). Throws IoError.
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

/// Throws IoError (exit 2) naming `flag` when the output `path` is one of `inputs` (files this command reads)
/// or lies inside one of them that is a directory (an output must never overwrite what it is made from).
void check_not_an_input(const std::string& path, const std::string& flag, const std::vector<std::string>& inputs);

/// Throws IoError (exit 2) when the outputs `json` (--json) and `video` (--video) name the same file: one
/// would replace the other.
void check_distinct_outputs(const std::string& json, const std::string& video);

}  // namespace ivrl
