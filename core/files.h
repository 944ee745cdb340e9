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

}  // namespace ivrl
