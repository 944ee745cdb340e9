#pragma once
// Drawing with gnuplot (pngcairo) the safe way, shared by ivrl-plot and ivrl-report: no shell and no
// temporary file (the script, with the data inline as datablocks, goes to gnuplot's stdin and the PNG comes
// back on its stdout), user text single-quoted, and the PNG written atomically.

#include <fmt/format.h>

#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/subprocess.h"

namespace ivrl::tools {

/// `s` as a gnuplot single-quoted string: inside one, only '' is special (no backquote or macro
/// substitution); control characters, which would end the command, become spaces.
inline std::string gnuplot_quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

/// Runs gnuplot on `script` (which must set a png terminal and `set output` to stdout) and writes the PNG
/// to `out` atomically. Throws Error (exit 1) with gnuplot's own reason when it fails, IoError when it is
/// not installed.
inline void render_gnuplot_png(const std::string& script, const std::string& out) {
  const ProcessResult gnuplot = run_process({"gnuplot"}, script, 256 << 20,
                                            "install it with 'apt-get install gnuplot-nox' (scripts/setup.sh does)");
  const std::string png_magic("\x89PNG\r\n\x1a\n", 8);
  if (!gnuplot.ok() || gnuplot.out.compare(0, png_magic.size(), png_magic) != 0) {
    std::string reason = gnuplot.err.empty() ? "no message" : gnuplot.err;
    // gnuplot echoes the failing line, then "line N: reason"; keep the reason.
    const std::size_t line = reason.find("line ");
    if (line != std::string::npos) reason = reason.substr(line);
    throw Error(fmt::format("gnuplot failed ({}): {}", gnuplot.exit.describe(), reason.substr(0, reason.find('\n'))),
                kExitFailure);
  }
  write_file_atomic(out, gnuplot.out);
}

}  // namespace ivrl::tools
