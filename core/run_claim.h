#pragma once
// A run directory claimed by this session (RunDir::claim) that is not yet a run: until commit(), its
// destruction removes what the claim created (the directory, or the marker it added), so bad input found
// after the claim leaves no half-made directory behind.

#include <string>

#include "core/run_dir.h"

namespace ivrl {

class RunClaim {
 public:
  /// Claims `path` (RunDir::check_path, then RunDir::claim). Throws IoError as they do.
  explicit RunClaim(const std::string& path);
  ~RunClaim();
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;

  const RunDir& run() const { return run_; }
  /// The run now exists (its config.yaml is written): keep it whatever happens next.
  void commit() { committed_ = true; }

 private:
  bool created_;
  bool marker_existed_;
  RunDir run_;
  bool committed_ = false;
};

}  // namespace ivrl
