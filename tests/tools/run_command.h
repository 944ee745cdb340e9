#pragma once
// Runs an ivrl executable as a user would and captures its exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <string>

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

}  // namespace ivrl::testing
