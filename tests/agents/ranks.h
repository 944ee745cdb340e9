#pragma once
// Runs a data-parallel world of forked processes in a test: rank 0 in the test's own process, the others
// forked first, each ending with its body's exit code.

#include <sys/wait.h>
#include <unistd.h>

#include <torch/torch.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <vector>

#include "agents/distributed.h"
#include "core/error.h"

namespace ivrl::testing {

/// The place of `rank` in a world of `world_size` on 127.0.0.1:`port`.
inline agents::WorldPlace place_of(int rank, int world_size, int port) {
  agents::WorldPlace place;
  place.rank = rank;
  place.world_size = world_size;
  place.local_rank = rank;
  place.master_port = port;
  return place;
}

/// Runs `body(rank)` in `world_size` processes and returns every rank's exit code: body's return value, an
/// Error's exit code (its message printed), or 99 for anything else.
inline std::vector<int> run_ranks(int world_size, const std::function<int(int)>& body) {
  auto guarded = [&](int rank) {
    try {
      return body(rank);
    } catch (const Error& e) {
      std::fprintf(stderr, "rank %d: %s\n", rank, e.what());
      return e.exit_code();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rank %d: unexpected: %s\n", rank, e.what());
      return 99;
    }
  };
  std::vector<pid_t> children;
  for (int rank = 1; rank < world_size; ++rank) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      torch::set_num_threads(1);  // no OpenMP pool inherited half-alive across fork
      ::_exit(guarded(rank));
    }
    children.push_back(pid);
  }
  std::vector<int> codes = {guarded(0)};
  for (const pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    codes.push_back(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  }
  return codes;
}

}  // namespace ivrl::testing
