#pragma once
// How a child process ended, decoded from waitpid's status (core/child_process.h, core/subprocess.h).

#include <string>

namespace ivrl {

struct ExitStatus {
  bool exited = false;  ///< it exited (rather than being killed by a signal)
  int status = 0;       ///< its exit status when it exited
  int signal = 0;       ///< the signal that killed it otherwise
  bool ok() const { return exited && status == 0; }
  /// "exit 2", "signal 9".
  std::string describe() const;
};

/// Decodes a status from waitpid.
ExitStatus exit_status_of(int wait_status);

}  // namespace ivrl
