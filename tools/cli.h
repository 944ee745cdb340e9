#pragma once
// What every ivrl executable does around its own work: the allocator policy first, CLI11 parsing with
// one-line errors, and a single catch that maps errors to DESIGN.md's exit codes.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

#include "core/allocator.h"
#include "core/config.h"
#include "core/error.h"

namespace ivrl::tools {

/// Parses argv into `app`. Returns -1 to go on, 0 after printing help, 2 after a one-line usage error.
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitSuccess;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return kExitSuccess;
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "{}: error: {}; run '{} --help' for usage\n", app.get_name(), e.what(), app.get_name());
    return kExitBadInput;
  }
}

/// Sets config `key` from the text of `flag` when the flag was given (its text is not empty); errors name
/// the flag and its value, e.g. "--threads -1: threads = -1: expected ...".
inline void apply_flag(ConfigSchema& schema, const std::string& key, const char* flag, const std::string& text) {
  if (!text.empty()) set_field(schema, key, text, std::string(flag) + " " + text);
}

/// Runs `body` under the process policy: allocator tuned first, ivrl::Error → its exit code (2 for bad
/// input) with its one-line message, anything else → 1.
template <class Body>
int run_tool(const char* name, Body&& body) {
  configure_allocator();
  try {
    return body();
  } catch (const Error& e) {
    fmt::print(stderr, "{}: error: {}\n", name, e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: internal error: {}\n", name, e.what());
    return kExitFailure;
  }
}

}  // namespace ivrl::tools
