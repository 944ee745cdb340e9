#pragma once
// A run directory (DESIGN.md's contract): config.yaml, progress.csv, event files, checkpoints/.

#include <string>
#include <string_view>

namespace ivrl {

class RunDir {
 public:
  /// Opens the run directory at `path`, creating it and its parents if needed. Throws IoError.
  /// Call it only once all inputs are validated, so bad input never leaves a half-made directory.
  static RunDir open(const std::string& path);

  const std::string& path() const { return path_; }
  /// The path of `name` inside the run directory.
  std::string file(std::string_view name) const;
  /// True if `name` exists inside the run directory.
  bool has(std::string_view name) const;
  /// The run's resolved config; resumes compare against it.
  std::string config_path() const { return file("config.yaml"); }
  std::string progress_path() const { return file("progress.csv"); }
  std::string checkpoints_path() const { return file("checkpoints"); }

 private:
  explicit RunDir(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace ivrl
