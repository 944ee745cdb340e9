#include "core/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "core/error.h"

extern char** environ;

namespace ivrl {

namespace {

// A pipe whose ends close themselves.
struct Pipe {
  int read = -1;
  int write = -1;
  Pipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      throw IoError(fmt::format("cannot create a pipe: {}", std::strerror(errno)), kExitFailure);
    }
    read = fds[0];
    write = fds[1];
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  void close_read() {
    if (read >= 0) ::close(read);
    read = -1;
  }
  void close_write() {
    if (write >= 0) ::close(write);
    write = -1;
  }
};

// Ignores SIGPIPE in this process while alive (a helper that exits early must not kill us).
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    ::sigaction(SIGPIPE, &ignore, &saved_);
  }
  ~IgnoreSigpipe() { ::sigaction(SIGPIPE, &saved_, nullptr); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  struct sigaction saved_ {};
};

// Reads what is available on `fd` into `out`; returns false at end of file. Throws past `cap` bytes.
bool drain(int fd, std::string& out, std::size_t cap, const std::string& program) {
  std::array<char, 65536> buffer;
  const ssize_t n = ::read(fd, buffer.data(), buffer.size());
  if (n < 0) return errno == EINTR || errno == EAGAIN;
  if (n == 0) return false;
  if (out.size() + static_cast<std::size_t>(n) > cap) {
    throw IoError(fmt::format("{} wrote more than {} bytes; stopped it", program, cap), kExitFailure);
  }
  out.append(buffer.data(), static_cast<std::size_t>(n));
  return true;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, std::string_view input, std::size_t max_output,
                          const std::string& not_found_hint) {
  if (argv.empty()) throw std::invalid_argument("run_process: no program");
  const std::string& program = argv[0];
  keep_children_waitable();
  Pipe in, out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out.write, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.write, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGXFSZ);  // the tools ignore it (run_tool); the program gets the default action
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const IgnoreSigpipe ignore_sigpipe;
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, program.c_str(), &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    if (spawned == ENOENT) throw IoError(fmt::format("{} is not installed; {}", program, not_found_hint), kExitFailure);
    throw IoError(fmt::format("cannot start {}: {}", program, std::strerror(spawned)), kExitFailure);
  }
  in.close_read();
  out.close_write();
  err.close_write();
  ::fcntl(in.write, F_SETFL, O_NONBLOCK);

  ProcessResult result;
  std::size_t written = 0;
  if (input.empty()) in.close_write();
  bool out_open = true;
  bool err_open = true;
  try {
    while (out_open || err_open) {
      std::array<pollfd, 3> fds{};
      nfds_t n = 0;
      if (out_open) fds[n++] = pollfd{out.read, POLLIN, 0};
      if (err_open) fds[n++] = pollfd{err.read, POLLIN, 0};
      if (in.write >= 0) fds[n++] = pollfd{in.write, POLLOUT, 0};
      if (::poll(fds.data(), n, -1) < 0) {
        if (errno == EINTR) continue;
        throw IoError(fmt::format("waiting for {}: {}", program, std::strerror(errno)), kExitFailure);
      }
      for (nfds_t i = 0; i < n; ++i) {
        if (fds[i].revents == 0) continue;
        if (fds[i].fd == out.read) out_open = drain(out.read, result.out, max_output, program);
        if (fds[i].fd == err.read) err_open = drain(err.read, result.err, max_output, program);
        if (fds[i].fd == in.write) {
          const ssize_t w = ::write(in.write, input.data() + written, input.size() - written);
          if (w > 0) written += static_cast<std::size_t>(w);
          if ((w < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) in.close_write();
        }
      }
    }
  } catch (...) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    throw;
  }
  in.close_write();
  int status = 0;
  pid_t got;
  while ((got = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  result.exit = got < 0 ? lost_exit_status() : exit_status_of(status);
  return result;
}

}  // namespace ivrl
