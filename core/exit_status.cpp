#include "core/exit_status.h"

#include <sys/wait.h>

#include <fmt/format.h>

namespace ivrl {

std::string ExitStatus::describe() const {
  return exited ? fmt::format("exit {}", status) : fmt::format("signal {}", signal);
}

ExitStatus exit_status_of(int wait_status) {
  ExitStatus e;
  e.exited = WIFEXITED(wait_status);
  e.status = e.exited ? WEXITSTATUS(wait_status) : 0;
  e.signal = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
  return e;
}

}  // namespace ivrl
