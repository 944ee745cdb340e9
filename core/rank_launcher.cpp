#include "core/rank_launcher.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <thread>

#include "core/child_process.h"
#include "core/error.h"
#include "core/signals.h"

namespace ivrl {

namespace {

using Clock = std::chrono::steady_clock;

// One rank's process and how it ended.
struct Rank {
  ChildProcess process;
  std::optional<ExitStatus> ended;
};

// The world's exit code once every rank has ended (see launch_ranks).
int world_exit_code(const std::vector<Rank>& ranks, bool failed) {
  for (const Rank& r : ranks) {
    const ExitStatus& s = *r.ended;
    if (s.exited && s.status != 0 && s.status != kExitFailure && s.status != kExitInterrupted) return s.status;
  }
  if (failed) return kExitFailure;
  for (const Rank& r : ranks) {
    if (!r.ended->ok()) return kExitInterrupted;
  }
  return 0;
}

}  // namespace

int free_local_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw IoError(fmt::format("cannot open a socket: {}", std::strerror(errno)), kExitFailure);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0;
  const int error = errno;
  ::close(fd);
  if (!ok) throw IoError(fmt::format("cannot find a free TCP port: {}", std::strerror(error)), kExitFailure);
  return ntohs(address.sin_port);
}

int launch_ranks(const RankLaunch& launch) {
  const int port = launch.master_port > 0 ? launch.master_port : free_local_port();
  StopSignals::install();
  std::vector<Rank> ranks;
  for (int r = 0; r < launch.nproc; ++r) {
    ChildOptions options;
    options.own_process_group = true;
    options.env = {{"RANK", std::to_string(r)},
                   {"LOCAL_RANK", std::to_string(r)},
                   {"WORLD_SIZE", std::to_string(launch.nproc)},
                   {"MASTER_ADDR", launch.master_addr},
                   {"MASTER_PORT", std::to_string(port)}};
    options.env.insert(options.env.end(), launch.env.begin(), launch.env.end());
    ranks.push_back(Rank{ChildProcess::start(launch.argv, options), std::nullopt});  // a throw stops those started
  }

  int first_failure = -1;
  bool forwarded = false;     // a stop signal was passed on to the ranks
  bool kill_pending = false;  // SIGKILL for the ranks still running at kill_at
  Clock::time_point kill_at;
  std::size_t running = ranks.size();
  while (running > 0) {
    // Every signal is forwarded; a rank's second, 2 s or more after its first, kills it.
    if (const int sig = StopSignals::take(); sig != 0) {
      for (Rank& r : ranks) r.process.signal(sig);
      forwarded = true;
    }
    for (std::size_t i = 0; i < ranks.size(); ++i) {
      Rank& r = ranks[i];
      if (r.ended) continue;
      r.ended = r.process.poll();
      if (!r.ended) continue;
      --running;
      // 130: the rank stopped at a signal (forwarded by us, or sent to one rank, which the world agrees on:
      // every rank writes its part of latest and exits 130). Not a failure that must end the others; nor is a
      // rank killed by a stop signal we forwarded (one still starting has no handler yet).
      const bool stopped = (r.ended->exited && r.ended->status == kExitInterrupted) ||
                           (forwarded && !r.ended->exited &&
                            (r.ended->signal == SIGINT || r.ended->signal == SIGTERM || r.ended->signal == SIGHUP));
      if (r.ended->ok() || stopped || first_failure >= 0) continue;
      first_failure = static_cast<int>(i);
      fmt::print(stderr, "{}: rank {} of {} ended ({}); stopping the other ranks\n", launch.name, i, launch.nproc,
                 r.ended->describe());
      for (Rank& other : ranks) other.process.signal(SIGTERM);
      kill_at = Clock::now() + launch.grace;
      kill_pending = true;
    }
    if (kill_pending && Clock::now() >= kill_at) {
      for (Rank& r : ranks) r.process.signal(SIGKILL);
      kill_pending = false;
    }
    if (running > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return world_exit_code(ranks, first_failure >= 0);
}

}  // namespace ivrl
