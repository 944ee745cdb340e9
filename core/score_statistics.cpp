#include "core/score_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/rng.h"

namespace ivrl {

namespace {

// Draws, within every task, as many runs as it has, with replacement, into `out` (same shape as `table`).
void resample(const TaskScores& table, Rng& rng, TaskScores& out) {
  for (std::size_t t = 0; t < table.size(); ++t) {
    const std::vector<double>& runs = table[t];
    std::vector<double>& drawn = out[t];
    for (std::size_t r = 0; r < runs.size(); ++r) drawn[r] = runs[rng.below(static_cast<std::uint32_t>(runs.size()))];
  }
}

void check_table(const TaskScores& table, const char* what) {
  if (table.empty()) throw std::invalid_argument(std::string(what) + ": no tasks");
  for (const std::vector<double>& runs : table) {
    if (runs.empty()) throw std::invalid_argument(std::string(what) + ": a task without runs");
    if (runs.size() > (1U << 31)) throw std::invalid_argument(std::string(what) + ": too many runs");
  }
}

// The percentile of sorted `values` at fraction `q`, interpolated linearly (numpy's default).
double percentile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

Estimate interval(double value, std::vector<double> draws, double confidence) {
  std::sort(draws.begin(), draws.end());
  const double tail = (1.0 - confidence) / 2.0;
  return Estimate{value, percentile(draws, tail), percentile(draws, 1.0 - tail)};
}

}  // namespace

double mean_of(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("mean_of: no values");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double interquartile_mean(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("interquartile_mean: no values");
  std::sort(values.begin(), values.end());
  const std::size_t cut = values.size() / 4;
  return std::accumulate(values.begin() + static_cast<std::ptrdiff_t>(cut),
                         values.end() - static_cast<std::ptrdiff_t>(cut), 0.0) /
         static_cast<double>(values.size() - 2 * cut);
}

std::vector<double> flatten(const TaskScores& table) {
  std::vector<double> all;
  for (const std::vector<double>& runs : table) all.insert(all.end(), runs.begin(), runs.end());
  return all;
}

Estimate stratified_bootstrap(const TaskScores& table, const TableStatistic& statistic,
                              const BootstrapOptions& options) {
  check_table(table, "stratified_bootstrap");
  Rng rng(options.seed);
  TaskScores drawn = table;
  std::vector<double> draws(static_cast<std::size_t>(std::max(1, options.repetitions)));
  for (double& d : draws) {
    resample(table, rng, drawn);
    d = statistic(drawn);
  }
  return interval(statistic(table), std::move(draws), options.confidence);
}

Estimate stratified_bootstrap(const TaskScores& x, const TaskScores& y, const PairStatistic& statistic,
                              const BootstrapOptions& options) {
  check_table(x, "stratified_bootstrap");
  check_table(y, "stratified_bootstrap");
  if (x.size() != y.size()) throw std::invalid_argument("stratified_bootstrap: the tables hold different tasks");
  Rng rng(options.seed);
  TaskScores dx = x;
  TaskScores dy = y;
  std::vector<double> draws(static_cast<std::size_t>(std::max(1, options.repetitions)));
  for (double& d : draws) {
    resample(x, rng, dx);
    resample(y, rng, dy);
    d = statistic(dx, dy);
  }
  return interval(statistic(x, y), std::move(draws), options.confidence);
}

double probability_of_improvement(const TaskScores& x, const TaskScores& y) {
  check_table(x, "probability_of_improvement");
  check_table(y, "probability_of_improvement");
  if (x.size() != y.size()) throw std::invalid_argument("probability_of_improvement: different tasks");
  double sum = 0;
  std::vector<double> sorted;
  for (std::size_t t = 0; t < x.size(); ++t) {
    // Each a beats the b below it and ties the b equal to it: counted by binary search in y sorted
    // (n log m; every pair compared was n m per bootstrap draw, minutes for thousands of seeds). The counts
    // are whole and half numbers, so the sum is exactly the pairwise one.
    sorted.assign(y[t].begin(), y[t].end());
    std::sort(sorted.begin(), sorted.end());
    double wins = 0;
    for (const double a : x[t]) {
      const auto [low, high] = std::equal_range(sorted.begin(), sorted.end(), a);
      wins += static_cast<double>(low - sorted.begin()) + 0.5 * static_cast<double>(high - low);
    }
    sum += wins / static_cast<double>(x[t].size() * y[t].size());
  }
  return sum / static_cast<double>(x.size());
}

std::vector<double> performance_profile(const TaskScores& table, const std::vector<double>& taus) {
  const std::vector<double> all = flatten(table);
  if (all.empty()) throw std::invalid_argument("performance_profile: no runs");
  std::vector<double> fractions;
  for (const double tau : taus) {
    const auto above = std::count_if(all.begin(), all.end(), [&](double s) { return s > tau; });
    fractions.push_back(static_cast<double>(above) / static_cast<double>(all.size()));
  }
  return fractions;
}

}  // namespace ivrl
