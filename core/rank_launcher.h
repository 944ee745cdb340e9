#pragma once
// `ivrl-train --nproc N`: N ranks of one data-parallel world on this machine, started as torchrun does (the
// same command line, RANK, LOCAL_RANK, WORLD_SIZE, MASTER_ADDR and MASTER_PORT in each one's environment), with
// SIGINT and SIGTERM forwarded to all of them, and a rank that fails ending the others.

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace ivrl {

struct RankLaunch {
  std::vector<std::string> argv;  ///< the program (a path) and its arguments, the same for every rank
  int nproc = 1;                  ///< ranks to start
  std::string master_addr = "127.0.0.1";
  int master_port = 0;                                   ///< 0: a port free now
  std::chrono::milliseconds grace{30'000};               ///< after a rank fails, how long the others get before SIGKILL
  std::string name = "ivrl-train";                       ///< the name messages start with
  std::vector<std::pair<std::string, std::string>> env;  ///< further variables every rank gets
};

/// Starts the ranks (each in a process group of its own, so that a terminal's Ctrl-C reaches a rank once:
/// through the launcher), waits for all, and returns the world's exit code: 0 when every rank
/// succeeded; 130 when a forwarded SIGINT/SIGTERM stopped them; otherwise the lowest rank's code other than
/// 1 and 130 (2: bad input), else 1. When a rank fails it prints one line naming it and
/// sends SIGTERM to the others, then SIGKILL to those still running after `grace`. Throws IoError when a rank
/// cannot be started (the ones started are stopped first).
int launch_ranks(const RankLaunch& launch);

/// A TCP port on 127.0.0.1 that was free a moment ago. Throws IoError.
int free_local_port();

}  // namespace ivrl
