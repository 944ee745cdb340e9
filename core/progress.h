#pragma once
// The training progress line: steps done, agent steps/s and frames/s, ETA and the last score. On a terminal
// it redraws in place; otherwise (CI logs, files) it prints a plain line every `plain_interval_s` seconds.

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace ivrl {

/// Seconds on a monotonic clock; injectable so tests can drive time.
using Clock = std::function<double()>;
/// The process's steady clock in seconds.
double steady_seconds();
/// True when `stream` is an interactive terminal.
bool is_terminal(std::FILE* stream);

struct ProgressOptions {
  std::int64_t total_steps = 0;    ///< the run's target in agent steps (0: unknown, no ETA)
  std::int64_t start_steps = 0;    ///< steps already done when this line starts (a resumed run)
  bool terminal = false;           ///< redraw in place (true) or print plain periodic lines (false)
  double redraw_interval_s = 0.1;  ///< minimum seconds between redraws on a terminal
  double plain_interval_s = 10.0;  ///< seconds between plain lines
};

/// What the line shows at one moment.
struct ProgressSnapshot {
  std::int64_t steps = 0;            ///< agent steps so far (one action of one env)
  std::int64_t frames = 0;           ///< frames so far (steps × frame skip)
  std::optional<double> last_score;  ///< mean score of recent episodes, when any finished
};

class ProgressLine {
 public:
  ProgressLine(std::FILE* out, ProgressOptions options, Clock clock = steady_seconds);

  /// Shows `snapshot` if the redraw or plain-line interval has passed since the last output.
  void update(const ProgressSnapshot& snapshot);
  /// Shows `snapshot` unconditionally and ends the line.
  void finish(const ProgressSnapshot& snapshot);
  /// The text of the line for `snapshot` at time `now` (no terminal control characters).
  std::string render(const ProgressSnapshot& snapshot, double now) const;

 private:
  void emit(const ProgressSnapshot& snapshot, double now, bool final_line);

  std::FILE* out_;
  ProgressOptions options_;
  Clock clock_;
  double start_time_;
  double last_output_time_;
  std::size_t last_width_ = 0;
};

/// "1h02m", "5m08s", "42s": a duration for humans.
std::string format_duration(double seconds);
/// "1,234,567": an integer with thousands separators.
std::string format_count(std::int64_t value);

}  // namespace ivrl
