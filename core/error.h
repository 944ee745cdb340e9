#pragma once
// ivrl's error hierarchy. Every message is one line that names the file, key or value at fault and says
// what is allowed; `main` catches once and exits with `exit_code()`.

#include <stdexcept>
#include <string>

namespace ivrl {

/// Process exit codes of every ivrl executable (DESIGN.md: 0 success, 2 bad input, 1 anything else).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Base of all errors ivrl raises on purpose. Defaults to "bad input" (exit code 2).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, int exit_code = kExitBadInput)
      : std::runtime_error(message), exit_code_(exit_code) {}
  /// The exit code an executable should return for this error.
  int exit_code() const noexcept { return exit_code_; }

 private:
  int exit_code_;
};

/// A config file, key, value or `--set` override is malformed, unknown or out of range.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A command-line flag or its value is wrong.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// An environment cannot be built or driven as asked (unknown name, bad scenario, bad action).
class EnvError : public Error {
 public:
  using Error::Error;
};

/// A checkpoint is missing, truncated, corrupted or does not match the run.
class CheckpointError : public Error {
 public:
  using Error::Error;
};

/// A file or directory cannot be read or written (missing, permissions, full disk). Reads of files the
/// user named are bad input (exit 2); failures of the machine (a full disk, an I/O error) exit 1.
class IoError : public Error {
 public:
  using Error::Error;
};

/// The exit code for an operation that failed with `error` (an errno value): 1 when the machine failed it
/// (no space, quota, I/O error, out of memory), 2 when the path or the input was at fault.
int exit_code_for_errno(int error);

/// The fix for a write that failed with `error`, as " (...)" to append to its message: free disk space for
/// a full disk or quota, raise the file size limit (ulimit -f) for EFBIG; "" for any other cause. With
/// `resumable`, the fix says the run resumes once it is done, else that the command is to be rerun.
std::string write_failure_fix(int error, bool resumable);

}  // namespace ivrl
