#include "core/fan_out_choice.h"

#include <algorithm>

namespace ivrl {

namespace {
constexpr double kMeanWeight = 1.0 / 64;  // the sliding window of the current way's mean
}  // namespace

FanOutChoice::FanOutChoice(FanOutChoiceOptions options)
    : options_(options), until_probe_(options.first_probe), probe_gap_(options.first_probe) {}

void FanOutChoice::record(double seconds) {
  if (probing_) {
    probe_seconds_ += seconds;
    ++probe_taken_;
    const double budget = options_.margin * mean_ * options_.probe_steps;
    if (probe_seconds_ >= budget) {
      end_probe(false);  // already over what the current way needs for the whole probe: it cannot win
    } else if (probe_taken_ == options_.probe_steps) {
      end_probe(true);
    }
    return;
  }
  mean_ = measured_ == 0 ? seconds : mean_ + kMeanWeight * (seconds - mean_);
  ++measured_;
  if (verify_left_ > 0) {
    verify_seconds_ += seconds;
    if (--verify_left_ == 0) verify_switch();
    return;
  }
  if (--until_probe_ <= 0 && measured_ >= options_.probe_steps) {
    probing_ = true;
    probe_seconds_ = 0;
    probe_taken_ = 0;
    ++probes_;
  }
}

void FanOutChoice::end_probe(bool won) {
  probing_ = false;
  if (won) {
    // A short probe can be lucky (a busy core's neighbour just gave it up for a moment): the switch holds
    // only if the new way's mean over the next verify_steps also beats the old way's.
    left_mean_ = mean_;
    current_fan_out_ = !current_fan_out_;
    mean_ = probe_seconds_ / probe_taken_;
    measured_ = probe_taken_;
    verify_left_ = options_.verify_steps;
    verify_seconds_ = 0;
    ++switches_;
    return;
  }
  probe_gap_ = std::min(probe_gap_ * 2, options_.max_probe_gap);
  until_probe_ = probe_gap_;
}

void FanOutChoice::verify_switch() {
  const double new_mean = verify_seconds_ / options_.verify_steps;
  if (new_mean < left_mean_) {
    probe_gap_ = options_.first_probe;  // the loads changed: look again soon
  } else {
    current_fan_out_ = !current_fan_out_;  // the probe was lucky: back to the way that was faster
    mean_ = left_mean_;
    --switches_;
    ++reverts_;
    probe_gap_ = std::min(probe_gap_ * 2, options_.max_probe_gap);
  }
  until_probe_ = probe_gap_;
}

}  // namespace ivrl
