#pragma once
// What every ivrl executable does around its own work: the allocator policy first, CLI11 parsing with
// one-line errors, and a single catch that maps errors to DESIGN.md's exit codes.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

#include "core/allocator.h"
#include "core/config.h"
#include "core/error.h"
#include "core/text.h"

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

/// The first line of `message` (a LibTorch error carries a backtrace below it), control characters escaped.
inline std::string one_line(const std::string& message) {
  return printable(message.substr(0, message.find('\n')));
}

/// Runs `body` under the process policy: allocator tuned first, ivrl::Error → its exit code (2 for bad
/// input) with its one-line message, anything else → 1.
template <class Body>
int run_tool(const char* name, Body&& body) {
  configure_allocator();
  try {
    return body();
  } catch (const Error& e) {
    fmt::print(stderr, "{}: error: {}\n", name, one_line(e.what()));
    return e.exit_code();
  } catch (const std::filesystem::filesystem_error& e) {
    const std::string path = e.path1().empty() ? std::string() : e.path1().string() + ": ";
    fmt::print(stderr, "{}: error: {}{}; check the path\n", name, one_line(path), one_line(e.code().message()));
    return exit_code_for_errno(e.code().value());
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "{}: error: out of memory; lower --num-envs, the replay buffer or the network size\n", name);
    return kExitFailure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: internal error: {}\n", name, one_line(e.what()));
    return kExitFailure;
  }
}

}  // namespace ivrl::tools
