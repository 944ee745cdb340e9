#pragma once
// The aggregate statistics of "Deep RL at the Edge of the Statistical Precipice" (Agarwal et al., 2021; the
// rliable library), on a score table of runs per task: the interquartile mean, stratified-bootstrap
// confidence intervals (runs resampled with replacement within each task, percentile interval), the
// probability of improvement and the performance profile. Deterministic: the bootstrap takes a seed.

#include <cstdint>
#include <functional>
#include <vector>

namespace ivrl {

/// Scores per task: `tasks[t][r]` is run r's score on task t (tasks may hold different run counts).
using TaskScores = std::vector<std::vector<double>>;

/// The mean of all values.
double mean_of(const std::vector<double>& values);

/// The interquartile mean as rliable computes it (scipy.stats.trim_mean(x, 0.25)): the mean of the values
/// left after removing floor(n / 4) of the lowest and as many of the highest. Below 4 values that is the mean.
/// `values` must not be empty.
double interquartile_mean(std::vector<double> values);

/// A statistic of a score table (e.g. the IQM of all its scores).
using TableStatistic = std::function<double(const TaskScores&)>;

/// A point estimate with its confidence interval.
struct Estimate {
  double value = 0;  ///< the statistic of the table itself
  double low = 0;    ///< the interval's lower end
  double high = 0;   ///< its upper end
};

struct BootstrapOptions {
  int repetitions = 10000;  ///< resampled tables
  double confidence = 0.95;
  std::uint64_t seed = 0;
};

/// `statistic` of `table` with a stratified-bootstrap percentile interval: each repetition draws, within
/// every task, as many runs as it has, with replacement. Every task must hold at least one run.
Estimate stratified_bootstrap(const TaskScores& table, const TableStatistic& statistic,
                              const BootstrapOptions& options = {});

/// The same for a statistic of two tables over the same tasks (each resampled on its own), e.g. the
/// probability of improvement of X over Y.
using PairStatistic = std::function<double(const TaskScores&, const TaskScores&)>;
Estimate stratified_bootstrap(const TaskScores& x, const TaskScores& y, const PairStatistic& statistic,
                              const BootstrapOptions& options = {});

/// P(X > Y): over the tasks, the mean of the Mann-Whitney probability that a run of X scores above a run of
/// Y on that task (ties count one half). `x` and `y` hold the same tasks.
double probability_of_improvement(const TaskScores& x, const TaskScores& y);

/// The performance profile: for each threshold tau, the fraction of all runs of `table` scoring above tau.
std::vector<double> performance_profile(const TaskScores& table, const std::vector<double>& taus);

/// All the scores of a table in one list (task by task).
std::vector<double> flatten(const TaskScores& table);

}  // namespace ivrl
