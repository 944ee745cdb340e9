#pragma once
// A child program run in the background: no shell, standard input from /dev/null, standard output and error
// appended to a log file (or shared with this process), and SIGTERM sent to it should the parent die (SIGKILL
// included), so a killed sweep leaves no orphan training in a run directory. By default it stays in the
// parent's process group, so a terminal's Ctrl-C reaches it as it reaches the parent, and Ctrl-Z / fg stop and
// continue both; a launcher that forwards signals itself puts it in a group of its own.

#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/exit_status.h"

namespace ivrl {

/// How a child starts.
struct ChildOptions {
  std::string log_path;  ///< its output appended there; empty: this process's standard output and error
  std::vector<std::pair<std::string, std::string>> env;  ///< variables set (or replaced) for it
  bool own_process_group = false;  ///< in a process group of its own (a terminal's Ctrl-C reaches only us)
};

class ChildProcess {
 public:
  /// Starts `argv` (argv[0] is a path, not looked up on PATH) with its output appended to `log_path`
  /// (created 0644; a symlink is refused). Throws IoError (exit 1) when the log cannot be opened or the
  /// program cannot be executed, naming which.
  static ChildProcess start(const std::vector<std::string>& argv, const std::string& log_path);
  /// Starts `argv` as `options` say (standard input from /dev/null). Throws IoError as above.
  static ChildProcess start(const std::vector<std::string>& argv, const ChildOptions& options);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// A child still running is sent SIGTERM and waited for (it writes its state and exits).
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  /// How it ended, once it has (without waiting; reported once); nothing while it runs.
  std::optional<ExitStatus> poll();
  /// Waits until it ends (a default ExitStatus when it was already reported).
  ExitStatus wait();
  /// Sends `sig` to it while it runs.
  void signal(int sig) const;

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;  ///< -1 once reaped
};

}  // namespace ivrl
