#pragma once
// Runs a list of programs as child processes (core/child_process.h), at most N at a time, in list order;
// one that fails or cannot start is reported and the others go on. The caller drives it with step() and
// can stop it: no new starts, a signal to those running, and their ends still reported.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/child_process.h"

namespace ivrl {

/// One program to run.
struct JobSpec {
  std::vector<std::string> argv;                              ///< argv[0] is a path
  std::string log_path;                                       ///< standard output and error are appended here
  std::vector<std::pair<std::string, std::string>> env = {};  ///< variables set (or replaced) for it
  /// Called just before it starts: a non-empty answer (why not) keeps it from starting, as a start error.
  std::function<std::string()> before_start = {};
};

/// A job that ended (or could not start: then `start_error` says why and `exit` is a default).
struct JobEnd {
  std::size_t index = 0;  ///< its place in the list
  ExitStatus exit;
  std::string start_error;
  bool ok() const { return start_error.empty() && exit.ok(); }
};

class JobPool {
 public:
  /// `max_running` >= 1.
  JobPool(std::vector<JobSpec> jobs, int max_running);

  /// Starts waiting jobs while fewer than max_running run (unless stopped), then waits up to `seconds` for
  /// running ones to end; returns those that ended (or failed to start) since the last call.
  std::vector<JobEnd> step(double seconds);
  /// Starts nothing more and sends `sig` to every running job.
  void stop(int sig);
  /// True when nothing runs and nothing more will start.
  bool finished() const;

  /// The indices of the running jobs, in start order.
  std::vector<std::size_t> running() const;
  /// How many jobs have not started yet.
  std::size_t waiting() const { return jobs_.size() - next_; }
  bool stopped() const { return stopped_; }

 private:
  struct Running {
    std::size_t index;
    ChildProcess child;
  };
  std::vector<JobSpec> jobs_;
  std::size_t max_running_;
  std::size_t next_ = 0;
  bool stopped_ = false;
  std::vector<Running> running_;
};

}  // namespace ivrl
