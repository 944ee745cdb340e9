#include "core/child_process.h"

#include <fcntl.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace ivrl {

namespace {

// What exec_child needs, prepared before the fork.
struct ExecPlan {
  char* const* args;
  char* const* envp;
  int log_fd;  ///< -1: keep standard output and error
  bool own_process_group;
};

// In the forked child: only async-signal-safe calls. Reports a failed exec's errno through `report`.
[[noreturn]] void exec_child(const ExecPlan& plan, int report, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the parent died before the request took hold
  if (plan.own_process_group) ::setpgid(0, 0);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  ::signal(SIGXFSZ, SIG_DFL);  // the program starts with the default action, whatever this process ignores
  // dup2 below clears close-on-exec on fd 0; when 0 was closed, /dev/null opens there and keeps the flag.
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int log_fd = plan.log_fd;
  if (null_fd < 0 || ::dup2(null_fd, STDIN_FILENO) < 0 ||
      (null_fd == STDIN_FILENO && ::fcntl(STDIN_FILENO, F_SETFD, 0) < 0) ||
      (log_fd >= 0 && (::dup2(log_fd, STDOUT_FILENO) < 0 || ::dup2(log_fd, STDERR_FILENO) < 0))) {
    const int e = errno;
    [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof(e));
    ::_exit(127);
  }
  // Nothing this process holds beyond 0, 1 and 2 reaches the program (best effort: old kernels lack the flag).
  ::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);
  ::execve(plan.args[0], plan.args, plan.envp);
  const int e = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &e, sizeof(e));
  ::_exit(127);
}

// The log file opened for appending, on a descriptor above 2. Throws IoError.
int open_log(const std::string& log_path) {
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
  return log_fd;
}

// This process's environment with `overrides` set or replaced, as "NAME=value" strings.
std::vector<std::string> environment_with(const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    const bool replaced =
        std::any_of(overrides.begin(), overrides.end(), [&](const auto& o) { return o.first == name; });
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [name, value] : overrides) env.push_back(name + "=" + value);
  return env;
}

}  // namespace

ChildProcess ChildProcess::start(const std::vector<std::string>& argv, const std::string& log_path) {
  ChildOptions options;
  options.log_path = log_path;
  return start(argv, options);
}

ChildProcess ChildProcess::start(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw IoError("ChildProcess: no program", kExitFailure);
  keep_children_waitable();
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::vector<std::string> env = environment_with(options.env);
  std::vector<char*> envp;
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const int log_fd = options.log_path.empty() ? -1 : open_log(options.log_path);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    const int e = errno;
    if (log_fd >= 0) ::close(log_fd);
    throw IoError(fmt::format("cannot start {}: {}", argv[0], std::strerror(e)), kExitFailure);
  }
  const pid_t parent = ::getpid();
  const ExecPlan plan{args.data(), envp.data(), log_fd, options.own_process_group};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(report[0]);
    exec_child(plan, report[1], parent);
  }
  const int fork_errno = errno;
  if (log_fd >= 0) ::close(log_fd);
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
  if (got < 0 && errno == ECHILD) {
    pid_ = -1;
    return lost_exit_status();
  }
  if (got != pid_) return std::nullopt;
  pid_ = -1;
  return exit_status_of(status);
}

ExitStatus ChildProcess::wait() {
  if (pid_ <= 0) return ExitStatus{};
  int status = 0;
  pid_t got;
  while ((got = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return got < 0 ? lost_exit_status() : exit_status_of(status);
}

void ChildProcess::signal(int sig) const {
  if (pid_ > 0) ::kill(pid_, sig);
}

}  // namespace ivrl
