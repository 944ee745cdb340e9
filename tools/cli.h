#pragma once
// What every ivrl executable does around its own work: the allocator policy first, CLI11 parsing with
// one-line errors, and a single catch that maps errors to DESIGN.md's exit codes.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <system_error>

#include "core/allocator.h"
#include "core/config.h"
#include "core/error.h"
#include "core/signals.h"
#include "core/text.h"
#include "tools/openmp_policy.h"

namespace ivrl::tools {

/// Throws UsageError for the first option of `app` (or of a subcommand it ran) given an empty value: an
/// empty value never silently means "the default".
inline void reject_empty_values(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() == 0 || option->get_type_size() == 0) continue;  // not given, or a switch
    for (const std::string& value : option->results()) {
      if (value.empty()) {
        const std::string name = option->get_name(false, true);
        throw UsageError(fmt::format("{}: the value is empty; give a value or leave the option out (run '{} --help')",
                                     name.empty() ? option->get_name() : name, app.get_name()));
      }
    }
  }
  for (const CLI::App* sub : app.get_subcommands()) reject_empty_values(*sub);
}

/// Parses argv into `app`. Returns -1 to go on, 0 after printing help, 2 after a one-line usage error.
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    reject_empty_values(app);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitSuccess;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitSuccess;
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "{}: error: {}; run '{} --help' for usage\n", app.get_name(), printable(e.what()),
               app.get_name());
    return kExitBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "{}: error: {}\n", app.get_name(), printable(e.what()));
    return kExitBadInput;
  }
}

/// Sets config `key` from the text of `flag` when the flag was given (its text is not empty); errors name
/// the flag and its value, e.g. "--threads -1: threads = -1: expected ...".
inline void apply_flag(ConfigSchema& schema, const std::string& key, const char* flag, const std::string& text) {
  if (!text.empty()) set_field(schema, key, text, std::string(flag) + " " + text);
}

/// `message` as one line: a LibTorch error's backtrace (from "\nException raised from" or "\nframe #0") cut
/// off, control characters (newlines of a value echoed in it included) escaped, at most 2,000 characters.
inline std::string one_line(const std::string& message) {
  const std::size_t end = std::min(message.find("\nException raised from"), message.find("\nframe #0"));
  std::string line = printable(message.substr(0, end));
  if (line.size() > 2000) line = line.substr(0, 2000) + "...";
  return line;
}

/// Writes `line` to standard error; a failure there cannot be reported, so it is ignored (never an abort).
inline void tell_stderr(const std::string& line) {
  [[maybe_unused]] const int ignored = std::fputs(line.c_str(), stderr);
}

/// Throws Error (exit 130) when SIGINT or SIGTERM arrived (StopSignals, installed by the tool): what `done`
/// says was cut short, and nothing is written (staged outputs are removed as the error unwinds).
inline void throw_if_interrupted(const std::string& done) {
  if (!StopSignals::requested()) return;
  throw Error(fmt::format("interrupted by signal {} after {}; nothing was written", StopSignals::signal(), done),
              kExitInterrupted);
}

/// The line that reports that standard output could not be written; `error` is the failed write's errno.
inline std::string stdout_failure(const char* name, int error) {
  return fmt::format("{}: error: cannot write to standard output: {}{}\n", name, std::strerror(error),
                     write_failure_fix(error, /*resumable=*/false));
}

/// Runs `body` under the process policy: SIGXFSZ ignored (a write past the file size limit, ulimit -f, then
/// fails with EFBIG, which every writer reports and cleans up after, instead of killing the process with its
/// temporaries left behind), OMP_WAIT_POLICY checked and the allocator tuned first, ivrl::Error →
/// its exit code (2 for bad input) with its one-line message, anything else → 1; output that could not be
/// written to standard output (a full disk, a closed pipe), at the end or mid-way → 1.
template <class Body>
int run_tool(const char* name, Body&& body) {
  std::signal(SIGXFSZ, SIG_IGN);
  configure_allocator();
  int code = kExitFailure;
  try {
    check_openmp_wait_policy();
    code = body();
  } catch (const Error& e) {
    tell_stderr(fmt::format("{}: error: {}\n", name, one_line(e.what())));
    return e.exit_code();
  } catch (const std::filesystem::filesystem_error& e) {
    const std::string path = e.path1().empty() ? std::string() : e.path1().string() + ": ";
    tell_stderr(fmt::format("{}: error: {}{}; check the path\n", name, one_line(path), one_line(e.code().message())));
    return exit_code_for_errno(e.code().value());
  } catch (const std::bad_alloc&) {
    tell_stderr(
        fmt::format("{}: error: out of memory; lower --num-envs, the replay buffer or the network size\n", name));
    return kExitFailure;
  } catch (const std::system_error& e) {
    // fmt::print throws this when a write to standard output fails mid-way (a full disk, a closed pipe).
    tell_stderr(std::ferror(stdout) != 0 ? stdout_failure(name, e.code().value())
                                         : fmt::format("{}: internal error: {}\n", name, one_line(e.what())));
    return kExitFailure;
  } catch (const std::exception& e) {
    tell_stderr(fmt::format("{}: internal error: {}\n", name, one_line(e.what())));
    return kExitFailure;
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
    tell_stderr(stdout_failure(name, errno));
    return code == kExitSuccess ? kExitFailure : code;
  }
  return code;
}

}  // namespace ivrl::tools
