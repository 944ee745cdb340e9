#pragma once
// Runs a helper program (gnuplot) without a shell: the arguments are passed as they are, the input goes
// through a pipe and the output comes back through pipes, so no user text is ever parsed by a shell and no
// file in a shared directory is ever read back.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/exit_status.h"

namespace ivrl {

/// How a program ended and what it wrote.
struct ProcessResult {
  ExitStatus exit;
  std::string out;  ///< its standard output (at most the cap)
  std::string err;  ///< its standard error (at most the cap)
  bool ok() const { return exit.ok(); }
};

/// Runs `argv` (argv[0] looked up on PATH, no shell) with `input` on its standard input and collects its
/// standard output and error, each up to `max_output` bytes (more is an error). Throws IoError (exit 1)
/// when it cannot be started; `not_found_hint` then says how to install it if it does not exist.
ProcessResult run_process(const std::vector<std::string>& argv, std::string_view input, std::size_t max_output,
                          const std::string& not_found_hint);

}  // namespace ivrl
