#pragma once
// Whole-file reads and crash-safe writes. Errors are IoError naming the path and the OS's reason.

#include <string>
#include <string_view>

namespace ivrl {

/// The contents of `path`. Throws IoError if it cannot be read.
std::string read_file(const std::string& path);

/// Replaces `path` with `content` atomically: writes `path.tmp-<pid>` in the same directory, flushes it to
/// disk, then renames it over `path`. A crash or a full disk leaves either the old file or the new one,
/// never a mix; on failure the temporary is removed and IoError is thrown.
void write_file_atomic(const std::string& path, std::string_view content);

/// Writes `content` to `path` (a new file) and flushes it to disk. Throws IoError naming the path.
void write_file_synced(const std::string& path, std::string_view content);

/// Puts the finished directory `staged` at `path` atomically: swapped in one step with an existing `path`
/// (renameat2 RENAME_EXCHANGE), whose old contents are then removed, or renamed into place when `path` does
/// not exist. Readers see the old directory or the new one, never a mix or nothing. Throws IoError.
void replace_directory(const std::string& staged, const std::string& path);

}  // namespace ivrl
