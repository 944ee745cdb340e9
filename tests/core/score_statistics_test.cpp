#include "core/score_statistics.h"

#include <gtest/gtest.h>

#include <vector>

namespace ivrl {
namespace {

double iqm_of_all(const TaskScores& t) {
  return interquartile_mean(flatten(t));
}
double mean_of_all(const TaskScores& t) {
  return mean_of(flatten(t));
}

TEST(ScoreStatistics, TheInterquartileMeanDropsAQuarterAtEachEndAsScipysTrimMean) {
  EXPECT_DOUBLE_EQ(interquartile_mean({5, 1, 9}), 5.0);                 // n < 4: nothing cut, the mean
  EXPECT_DOUBLE_EQ(interquartile_mean({4, 1, 3, 2}), 2.5);              // cut 1 each side: (2 + 3) / 2
  EXPECT_DOUBLE_EQ(interquartile_mean({10, 0, 0, 0, 100}), 10.0 / 3);   // cut 1: (0 + 0 + 10) / 3
  EXPECT_DOUBLE_EQ(interquartile_mean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);  // cut 2: (3 + 4 + 5 + 6) / 4
  EXPECT_DOUBLE_EQ(mean_of({1, 2, 6}), 3.0);
  EXPECT_THROW(interquartile_mean({}), std::invalid_argument);
}

TEST(ScoreStatistics, TheBootstrapIntervalMatchesTheExactResamplingDistribution) {
  // Resampling 3 runs from {1, 2, 3}: 27 equally likely draws whose mean is 1, 4/3, 5/3, 2, 7/3, 8/3, 3
  // with counts 1, 3, 6, 7, 6, 3, 1. P(mean = 1) = 1/27 = 0.037 > 0.025, so the 95% interval is [1, 3];
  // P(mean <= 1) = 0.037 < 0.05 <= P(mean <= 4/3) = 0.148, so the 90% interval is [4/3, 8/3].
  const TaskScores table{{1, 2, 3}};
  const Estimate ci95 = stratified_bootstrap(table, mean_of_all, BootstrapOptions{10000, 0.95, 7});
  EXPECT_DOUBLE_EQ(ci95.value, 2.0);
  EXPECT_DOUBLE_EQ(ci95.low, 1.0);
  EXPECT_DOUBLE_EQ(ci95.high, 3.0);
  const Estimate ci90 = stratified_bootstrap(table, mean_of_all, BootstrapOptions{10000, 0.90, 7});
  EXPECT_DOUBLE_EQ(ci90.low, 4.0 / 3);
  EXPECT_DOUBLE_EQ(ci90.high, 8.0 / 3);
  // Two runs {0, 1}: means 0, 1/2, 1 with probabilities 1/4, 1/2, 1/4; a 40% interval is [1/2, 1/2].
  const Estimate narrow = stratified_bootstrap(TaskScores{{0, 1}}, mean_of_all, BootstrapOptions{10000, 0.40, 3});
  EXPECT_DOUBLE_EQ(narrow.low, 0.5);
  EXPECT_DOUBLE_EQ(narrow.high, 0.5);
}

TEST(ScoreStatistics, TheBootstrapResamplesWithinEachTaskOnly) {
  // Each task is constant, so a stratified resample never changes the table: the interval is the point.
  // (Pooling the runs would mix the 0s and 10s and give a wide interval.)
  const TaskScores table{{0, 0}, {10, 10, 10}};
  const Estimate e = stratified_bootstrap(table, iqm_of_all, BootstrapOptions{2000, 0.95, 1});
  EXPECT_DOUBLE_EQ(e.value, 10.0 * 2 / 3);  // IQM of {0, 0, 10, 10, 10}: cut 1 each side: (0 + 10 + 10) / 3
  EXPECT_DOUBLE_EQ(e.low, e.value);
  EXPECT_DOUBLE_EQ(e.high, e.value);
  // The same seed gives the same interval; another seed may differ only by resampling noise.
  const TaskScores noisy{{1, 5, 2, 8, 3}, {4, 4, 9}};
  const Estimate a = stratified_bootstrap(noisy, iqm_of_all, BootstrapOptions{500, 0.95, 11});
  const Estimate b = stratified_bootstrap(noisy, iqm_of_all, BootstrapOptions{500, 0.95, 11});
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, a.value);
  EXPECT_GE(a.high, a.value);
}

TEST(ScoreStatistics, TheProbabilityOfImprovementIsTheMeanOverTasksOfMannWhitney) {
  // Task 1: pairs (1,2) (1,2) (2,2) (2,2) (3,2) (3,2) -> 0 + 0 + 1/2 + 1/2 + 1 + 1 = 3 of 6; task 2: 1.
  const TaskScores x{{1, 2, 3}, {5}};
  const TaskScores y{{2, 2}, {1}};
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, y), (0.5 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(probability_of_improvement(y, x), (0.5 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, x), 0.5);
  const Estimate e = stratified_bootstrap(x, y, probability_of_improvement, BootstrapOptions{2000, 0.95, 5});
  EXPECT_DOUBLE_EQ(e.value, 0.75);
  EXPECT_GE(e.low, 0.5);  // task 2 is always 1; task 1 lies in [0, 1]
  EXPECT_LE(e.high, 1.0);
  EXPECT_THROW(probability_of_improvement(x, TaskScores{{1}}), std::invalid_argument);
}

// Counted by binary search (n log m per draw instead of every pair): exactly the pairwise count, ties
// included, on tables of many ties and sizes.
TEST(ScoreStatistics, TheProbabilityOfImprovementEqualsThePairwiseCountExactly) {
  std::uint64_t state = 12345;
  const auto next = [&state](int range) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(range));
  };
  for (int trial = 0; trial < 50; ++trial) {
    TaskScores x(3), y(3);
    for (std::size_t t = 0; t < 3; ++t) {
      for (int i = 0, n = 1 + next(40); i < n; ++i) x[t].push_back(0.5 * next(12));
      for (int i = 0, n = 1 + next(40); i < n; ++i) y[t].push_back(0.5 * next(12));
    }
    double sum = 0;
    for (std::size_t t = 0; t < 3; ++t) {
      double wins = 0;
      for (const double a : x[t]) {
        for (const double b : y[t]) wins += a > b ? 1.0 : a == b ? 0.5 : 0.0;
      }
      sum += wins / static_cast<double>(x[t].size() * y[t].size());
    }
    EXPECT_EQ(probability_of_improvement(x, y), sum / 3) << trial;
  }
}

TEST(ScoreStatistics, ThePerformanceProfileIsTheFractionOfRunsAboveEachThreshold) {
  const std::vector<double> profile = performance_profile(TaskScores{{0.1, 0.5}, {0.9}}, {0.0, 0.5, 0.95});
  ASSERT_EQ(profile.size(), 3u);
  EXPECT_DOUBLE_EQ(profile[0], 1.0);
  EXPECT_DOUBLE_EQ(profile[1], 1.0 / 3);  // strictly above: 0.5 does not count
  EXPECT_DOUBLE_EQ(profile[2], 0.0);
}

}  // namespace
}  // namespace ivrl
