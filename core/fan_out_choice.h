#pragma once
// Chooses, step by step, whether a fork-join step fans out to a thread pool or runs inline on the calling
// thread, from the step times it is told. Fanning out only pays while every thread gets a core: beside a
// process that keeps a core busy, one step of 2 envs on 2 threads waits for a descheduled worker (measured:
// 117k agent steps/s idle, 4k with one core busy). So it measures both ways and keeps the faster: the
// current way's mean step time over a sliding window, the other way's over a short probe now and then. A
// probe that cannot win stops early, a probe that wins must be confirmed by the new way's mean over the next
// steps (a probe can be lucky), and probes that lose come ever more rarely (doubling up to a cap), so the
// slow way costs at most about 1% of the time. The choice changes timing only, never results.

#include <cstdint>

namespace ivrl {

struct FanOutChoiceOptions {
  int probe_steps = 16;                  ///< steps a probe of the other way lasts at most
  std::int64_t first_probe = 256;        ///< steps before the first probe (of inline, the start being fan-out)
  std::int64_t max_probe_gap = 1 << 16;  ///< the longest gap between probes
  double margin = 0.9;                   ///< the other way must take below margin × the current way's time
  int verify_steps = 256;                ///< steps after a switch over which the new way must stay faster
};

class FanOutChoice {
 public:
  explicit FanOutChoice(FanOutChoiceOptions options = {});

  /// True when the next step should fan out.
  bool fan_out() const { return probing_ ? !current_fan_out_ : current_fan_out_; }
  /// Records the wall time of the step just taken the way fan_out() said.
  void record(double seconds);

  /// Switches that held (the new way stayed faster over verify_steps).
  int switches() const { return switches_; }
  /// Switches undone because the new way was slower after all.
  int reverts() const { return reverts_; }
  /// Probes started.
  int probes() const { return probes_; }

 private:
  void end_probe(bool won);
  void verify_switch();

  FanOutChoiceOptions options_;
  bool current_fan_out_ = true;
  bool probing_ = false;
  double mean_ = 0;            ///< the current way's mean step time (exponential, ~64 steps)
  std::int64_t measured_ = 0;  ///< steps the current way has been timed since it became current
  double probe_seconds_ = 0;
  int probe_taken_ = 0;
  std::int64_t until_probe_;
  std::int64_t probe_gap_;
  double left_mean_ = 0;  ///< the mean of the way a switch left, until the switch is verified
  int verify_left_ = 0;
  double verify_seconds_ = 0;
  int switches_ = 0;
  int reverts_ = 0;
  int probes_ = 0;
};

}  // namespace ivrl
