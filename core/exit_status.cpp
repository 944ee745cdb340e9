#include "core/exit_status.h"

#include <signal.h>
#include <sys/wait.h>

#include <fmt/format.h>

namespace ivrl {

std::string ExitStatus::describe() const {
  if (lost) return "an unknown end (reaped elsewhere)";
  return exited ? fmt::format("exit {}", status) : fmt::format("signal {}", signal);
}

ExitStatus exit_status_of(int wait_status) {
  ExitStatus e;
  e.exited = WIFEXITED(wait_status);
  e.status = e.exited ? WEXITSTATUS(wait_status) : 0;
  e.signal = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
  return e;
}

ExitStatus lost_exit_status() {
  ExitStatus e;
  e.lost = true;
  return e;
}

void keep_children_waitable() {
  struct sigaction current {};
  if (::sigaction(SIGCHLD, nullptr, &current) != 0) return;
  if (current.sa_handler == SIG_IGN || (current.sa_flags & SA_NOCLDWAIT) != 0) ::signal(SIGCHLD, SIG_DFL);
}

}  // namespace ivrl
