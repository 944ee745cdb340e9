#pragma once
// Runs an ivrl executable as a user would and captures its exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_support.h"

namespace ivrl::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `command` (a shell command line) with output captured in `dir`.
inline CommandResult run_command(const std::string& command, const ScratchDir& dir) {
  const std::string out = dir.file("stdout.txt");
  const std::string err = dir.file("stderr.txt");
  const int status = std::system((command + " >" + out + " 2>" + err + " </dev/null").c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(out);
  result.err = slurp(err);
  return result;
}

/// Asserts a run failed as bad input: exit code 2 and exactly one line on stderr containing `needle`.
inline void expect_bad_input(const CommandResult& result, const std::string& args, const std::string& needle) {
  EXPECT_EQ(result.exit_code, 2) << args << "\n" << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find(needle), std::string::npos) << result.err;
}

/// `text` split on spaces.
inline std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// Starts `program` with `args` and the variables `env` in the background; stderr goes to `err`, stdout
/// to /dev/null. Returns its pid.
inline pid_t spawn_program(const char* program, const std::vector<std::string>& args, const std::string& err,
                           const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (std::freopen(err.c_str(), "w", stderr) == nullptr || std::freopen("/dev/null", "w", stdout) == nullptr) {
      _exit(99);
    }
    execv(program, argv.data());
    _exit(98);
  }
  return pid;
}

/// Waits for `pid`: its exit code, or minus the signal that killed it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// A test fixture that runs one tool binary with arguments in a scratch directory.
class ToolTest : public ::testing::Test {
 protected:
  explicit ToolTest(std::string binary) : binary_(std::move(binary)) {}
  CommandResult run(const std::string& args) { return run_command(binary_ + " " + args, dir_); }
  void expect_bad_input(const std::string& args, const std::string& needle) {
    testing::expect_bad_input(run(args), args, needle);
  }

  std::string binary_;
  ScratchDir dir_;
};

}  // namespace ivrl::testing
