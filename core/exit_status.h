#pragma once
// How a child process ended, decoded from waitpid's status (core/child_process.h, core/subprocess.h).

#include <string>

namespace ivrl {

struct ExitStatus {
  bool exited = false;  ///< it exited (rather than being killed by a signal)
  int status = 0;       ///< its exit status when it exited
  int signal = 0;       ///< the signal that killed it otherwise
  bool lost = false;    ///< reaped by something else (waitpid: ECHILD): how it ended is unknown
  bool ok() const { return exited && status == 0; }
  /// "exit 2", "signal 9", "an unknown end (reaped elsewhere)".
  std::string describe() const;
};

/// Decodes a status from waitpid.
ExitStatus exit_status_of(int wait_status);

/// The status of a child that waitpid reports as no child of ours (ECHILD).
ExitStatus lost_exit_status();

/// Restores SIGCHLD's default action when this process was started with it ignored (or SA_NOCLDWAIT): the
/// kernel then reaps children itself, and waiting for one would never see how it ended. Called before any
/// child starts.
void keep_children_waitable();

}  // namespace ivrl
