#include "agents/training_log.h"

#include <algorithm>
#include <limits>

#include "core/progress.h"

namespace ivrl::agents {

void RecentMean::push(double value) {
  values_.push_back(value);
  sum_ += value;
  if (values_.size() > 100) {
    sum_ -= values_.front();
    values_.pop_front();
  }
}

double RecentMean::mean() const {
  // No episode has ended yet: no score, not a score of 0 (progress.csv writes nan, the tools show "–").
  return values_.empty() ? std::numeric_limits<double>::quiet_NaN() : sum_ / static_cast<double>(values_.size());
}

TrainingLog::TrainingLog(int num_utilities, int frame_skip)
    : num_utilities_(num_utilities),
      frame_skip_(frame_skip),
      needs_sum_(static_cast<std::size_t>(num_utilities), 0.0),
      last_time_(steady_seconds()) {}

void TrainingLog::add_weights(const float* weights) {
  for (int k = 0; k < num_utilities_; ++k) needs_sum_[static_cast<std::size_t>(k)] += weights[k];
  ++needs_count_;
}

void TrainingLog::end_episode(double score, double innate_return, double tics) {
  scores_.push(score);
  innate_returns_.push(innate_return);
  tics_.push(tics);
  ++episodes_;
}

ProgressRow TrainingLog::row(std::int64_t steps) {
  const double now = steady_seconds();
  ProgressRow row;
  row.env_steps = steps;
  row.frames = steps * frame_skip_;
  row.episodes = episodes_;
  row.score_mean = scores_.mean();
  row.innate_return_mean = innate_returns_.mean();
  row.episode_tics_mean = tics_.mean();
  row.agent_steps_per_s = static_cast<double>(steps - last_steps_) / std::max(1e-9, now - last_time_);
  for (const double sum : needs_sum_) {
    row.needs.push_back(sum / static_cast<double>(std::max<std::int64_t>(1, needs_count_)));
  }
  std::fill(needs_sum_.begin(), needs_sum_.end(), 0.0);
  needs_count_ = 0;
  last_time_ = now;
  last_steps_ = steps;
  return row;
}

TrainingLogState TrainingLog::state() const {
  return TrainingLogState{scores_.values(), innate_returns_.values(), tics_.values(), episodes_};
}

void TrainingLog::restore(const TrainingLogState& state, std::int64_t steps) {
  scores_ = RecentMean();
  innate_returns_ = RecentMean();
  tics_ = RecentMean();
  for (const double v : state.scores) scores_.push(v);
  for (const double v : state.innate_returns) innate_returns_.push(v);
  for (const double v : state.tics) tics_.push(v);
  episodes_ = state.episodes;
  std::fill(needs_sum_.begin(), needs_sum_.end(), 0.0);
  needs_count_ = 0;
  last_time_ = steady_seconds();
  last_steps_ = steps;
}

}  // namespace ivrl::agents
