#pragma once
// What every training loop reports: episode statistics over the last 100 episodes, the mean needs weights
// acted with since the last row, and the agent-step rate, gathered into progress.csv rows.

#include <cstdint>
#include <deque>
#include <vector>

namespace ivrl::agents {

/// One progress.csv row: the contract columns, the algorithm family's metrics, the needs weights.
struct ProgressRow {
  std::int64_t env_steps = 0;
  std::int64_t frames = 0;
  std::int64_t episodes = 0;
  double score_mean = 0;          ///< native score, last 100 episodes (NaN before the first episode ends)
  double innate_return_mean = 0;  ///< summed innate (or baseline) reward per episode, last 100 episodes
  double episode_tics_mean = 0;
  double agent_steps_per_s = 0;
  std::vector<double> metrics;  ///< the family's metrics, in the order of its metric names
  std::vector<double> needs;    ///< mean needs weights acted with since the last row, per utility
};

/// Mean of the last (up to) 100 values pushed; NaN before the first.
class RecentMean {
 public:
  void push(double value);
  double mean() const;
  bool empty() const { return values_.empty(); }
  std::vector<double> values() const { return {values_.begin(), values_.end()}; }

 private:
  std::deque<double> values_;
  double sum_ = 0;
};

/// What a checkpoint keeps of a TrainingLog, so score_mean goes on smoothly after a resume.
struct TrainingLogState {
  std::vector<double> scores, innate_returns, tics;  ///< the last (up to) 100 episodes
  std::int64_t episodes = 0;
};

class TrainingLog {
 public:
  TrainingLog(int num_utilities, int frame_skip);

  /// Adds the weights one env acted with for one step.
  void add_weights(const float* weights);
  /// Records a finished episode.
  void end_episode(double score, double innate_return, double tics);
  /// The row after `steps` agent steps; resets the needs means and the rate window.
  ProgressRow row(std::int64_t steps);
  std::int64_t episodes() const { return episodes_; }
  TrainingLogState state() const;
  /// Restores a state after `steps` agent steps; the rate window and needs means restart now.
  void restore(const TrainingLogState& state, std::int64_t steps);

 private:
  int num_utilities_;
  int frame_skip_;
  RecentMean scores_, innate_returns_, tics_;
  std::int64_t episodes_ = 0;
  std::vector<double> needs_sum_;
  std::int64_t needs_count_ = 0;
  double last_time_;
  std::int64_t last_steps_ = 0;
};

}  // namespace ivrl::agents
