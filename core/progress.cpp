#include "core/progress.h"

#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>

namespace ivrl {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool is_terminal(std::FILE* stream) {
  return isatty(fileno(stream)) == 1;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto total = static_cast<std::int64_t>(std::llround(seconds));
  const std::int64_t hours = total / 3600;
  const std::int64_t minutes = (total % 3600) / 60;
  const std::int64_t secs = total % 60;
  if (hours > 0) return fmt::format("{}h{:02}m", hours, minutes);
  if (minutes > 0) return fmt::format("{}m{:02}s", minutes, secs);
  return fmt::format("{}s", secs);
}

std::string format_count(std::int64_t value) {
  // The magnitude as unsigned: -INT64_MIN does not fit an int64.
  const std::uint64_t magnitude = value < 0 ? 0 - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value);
  std::string digits = std::to_string(magnitude);
  std::string out;
  const std::size_t first = digits.size() % 3 == 0 ? 3 : digits.size() % 3;
  out += digits.substr(0, first);
  for (std::size_t i = first; i < digits.size(); i += 3) out += "," + digits.substr(i, 3);
  return value < 0 ? "-" + out : out;
}

ProgressLine::ProgressLine(std::FILE* out, ProgressOptions options, Clock clock)
    : out_(out), options_(options), clock_(std::move(clock)) {
  start_time_ = clock_();
  last_output_time_ = start_time_;
}

std::string ProgressLine::render(const ProgressSnapshot& snapshot, double now) const {
  const double elapsed = now - start_time_;
  const double done = static_cast<double>(snapshot.steps - options_.start_steps);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double frame_rate =
      snapshot.steps > 0 ? rate * static_cast<double>(snapshot.frames) / static_cast<double>(snapshot.steps) : 0.0;
  std::string line = "steps " + format_count(snapshot.steps);
  if (options_.total_steps > 0) {
    line += fmt::format("/{} ({:.1f}%)", format_count(options_.total_steps),
                        100.0 * static_cast<double>(snapshot.steps) / static_cast<double>(options_.total_steps));
  }
  line += fmt::format(" | {} steps/s, {} frames/s", format_count(std::llround(rate)),
                      format_count(std::llround(frame_rate)));
  if (options_.total_steps > 0) {
    const double remaining = static_cast<double>(options_.total_steps - snapshot.steps);
    line += " | ETA " + (rate > 0 ? format_duration(remaining / rate) : std::string("?"));
  }
  line += " | score " + (snapshot.last_score ? fmt::format("{:.2f}", *snapshot.last_score) : std::string("-"));
  return line;
}

void ProgressLine::emit(const ProgressSnapshot& snapshot, double now, bool final_line) {
  const std::string line = render(snapshot, now);
  if (options_.terminal) {
    // Pad with spaces over a longer previous line instead of relying on terminal escape codes.
    const std::size_t pad = last_width_ > line.size() ? last_width_ - line.size() : 0;
    fmt::print(out_, "\r{}{}{}", line, std::string(pad, ' '), final_line ? "\n" : "");
    last_width_ = line.size();
  } else {
    fmt::print(out_, "{}\n", line);
  }
  std::fflush(out_);
  last_output_time_ = now;
}

void ProgressLine::update(const ProgressSnapshot& snapshot) {
  const double now = clock_();
  const double interval = options_.terminal ? options_.redraw_interval_s : options_.plain_interval_s;
  if (now - last_output_time_ >= interval) emit(snapshot, now, false);
}

void ProgressLine::finish(const ProgressSnapshot& snapshot) {
  emit(snapshot, clock_(), true);
}

}  // namespace ivrl
