#include "core/child_process.h"

#include <fcntl.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace ivrl {

namespace {

// In the forked child: only async-signal-safe calls. Reports a failed exec's errno through `report`.
[[noreturn]] void exec_child(char* const* args, int log_fd, int report, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the parent died before the request took hold
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);  // dup2 below clears close-on-exec on fd 0
  if (null_fd < 0 || ::dup2(null_fd, STDIN_FILENO) < 0 || ::dup2(log_fd, STDOUT_FILENO) < 0 ||
      ::dup2(log_fd, STDERR_FILENO) < 0) {
    const int e = errno;
    [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof(e));
    ::_exit(127);
  }
  // Nothing this process holds beyond 0, 1 and 2 reaches the program (best effort: old kernels lack the flag).
  ::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);
  ::execv(args[0], args);
  const int e = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof(e));
  ::_exit(127);
}

}  // namespace

ChildProcess ChildProcess::start(const std::vector<std::string>& argv, const std::string& log_path) {
  if (argv.empty()) throw IoError("ChildProcess: no program", kExitFailure);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int log_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (log_fd < 0) {
    const int e = errno;
    throw IoError(fmt::format("{}: cannot open the log: {}", log_path, std::strerror(e)), kExitFailure);
  }
  struct stat info {};
  if (::fstat(log_fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(log_fd);
    throw IoError(fmt::format("{}: the log is not a regular file; remove it", log_path), kExitFailure);
  }
  if (log_fd <= STDERR_FILENO) {  // this process runs with 0, 1 or 2 closed: keep the log clear of them
    const int moved = ::fcntl(log_fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    ::close(log_fd);
    if (moved < 0)
      throw IoError(fmt::format("{}: cannot open the log: {}", log_path, std::strerror(errno)), kExitFailure);
    log_fd = moved;
  }
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(log_fd);
    throw IoError(fmt::format("cannot start {}: {}", argv[0], std::strerror(e)), kExitFailure);
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(report[0]);
    exec_child(args.data(), log_fd, report[1], parent);
  }
  const int fork_errno = errno;
  ::close(log_fd);
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    throw IoError(fmt::format("cannot start {}: {}", argv[0], std::strerror(fork_errno)), kExitFailure);
  }
  int exec_errno = 0;
  ssize_t n;
  while ((n = ::read(report[0], &exec_errno, sizeof(exec_errno))) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  ChildProcess child(pid);
  if (n > 0) {
    child.wait();
    throw IoError(fmt::format("cannot run {}: {}", argv[0], std::strerror(exec_errno)), kExitFailure);
  }
  return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(std::exchange(other.pid_, -1)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    if (pid_ > 0) {
      signal(SIGTERM);
      wait();
    }
    pid_ = std::exchange(other.pid_, -1);
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) {
    signal(SIGTERM);
    wait();
  }
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (pid_ <= 0) return std::nullopt;
  int status = 0;
  pid_t got;
  while ((got = ::waitpid(pid_, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (got != pid_) return std::nullopt;
  pid_ = -1;
  return exit_status_of(status);
}

ExitStatus ChildProcess::wait() {
  if (pid_ <= 0) return ExitStatus{};
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return exit_status_of(status);
}

void ChildProcess::signal(int sig) const {
  if (pid_ > 0) ::kill(pid_, sig);
}

}  // namespace ivrl
