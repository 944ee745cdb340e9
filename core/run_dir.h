#pragma once
// A run directory (DESIGN.md's contract): config.yaml, progress.csv, event files, checkpoints/, and ivrl's
// marker file .ivrl-run. A directory is a run directory only when it holds the marker or was new (missing or
// empty); while a process trains in it, it holds an exclusive advisory lock (flock) on the marker, so a second
// process on the same directory is refused instead of mixing two runs.

#include <string>
#include <string_view>
#include <vector>

#include "core/lock_file.h"

namespace ivrl {

class RunDir {
 public:
  /// The marker file naming a directory as ivrl's.
  static constexpr const char* kMarker = ".ivrl-run";

  /// Claims `path` for this process: creates it (and its parents) when missing; an existing directory must be
  /// empty or hold the marker; then locks the marker until the object dies. Throws IoError (exit 2) naming
  /// the path and the fix when the path is not a directory, is someone else's directory, is locked by
  /// another process (whose pid the message names), or cannot be created (exit 1 for a full disk).
  /// Call it only once all inputs are validated, so bad input never leaves a half-made directory.
  static RunDir claim(const std::string& path);
  /// Throws IoError (exit 2) unless `path` can name a directory here: not empty, no control characters,
  /// each name at most NAME_MAX bytes and the whole under PATH_MAX.
  static void check_path(const std::string& path);
  /// True when another process holds `path`'s run-directory lock now (it is training there).
  static bool busy(const std::string& path);

  RunDir(RunDir&& other) noexcept;
  RunDir& operator=(RunDir&&) = delete;
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;
  ~RunDir();

  const std::string& path() const { return path_; }
  /// True while `path()` is still this directory: false once it was removed, moved or replaced (its marker,
  /// which this object holds locked, is no longer there). Two system calls; cheap enough for every log row.
  bool intact() const { return lock_.is_at(file(kMarker)); }
  /// The path of `name` inside the run directory.
  std::string file(std::string_view name) const;
  /// True if `name` exists inside the run directory.
  bool has(std::string_view name) const;
  /// The names in the directory other than the marker (what a run has written), sorted.
  std::vector<std::string> contents() const;
  /// The run's resolved config; resumes compare against it.
  std::string config_path() const { return file("config.yaml"); }
  std::string progress_path() const { return file("progress.csv"); }
  std::string checkpoints_path() const { return file("checkpoints"); }
  /// The copy of the scenario file the run was started with.
  std::string scenario_path() const { return file("scenario.yaml"); }

 private:
  RunDir(std::string path, LockFile lock) : path_(std::move(path)), lock_(std::move(lock)) {}
  std::string path_;
  LockFile lock_;
};

}  // namespace ivrl
