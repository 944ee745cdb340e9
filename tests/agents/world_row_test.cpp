#include "agents/world_row.h"

#include <gtest/gtest.h>

#include <vector>

namespace ivrl::agents {
namespace {

ProgressRow row_of(std::int64_t steps, std::int64_t episodes, double score, double rate, double metric, double need) {
  ProgressRow row;
  row.env_steps = steps;
  row.frames = steps * 4;
  row.episodes = episodes;
  row.score_mean = score;
  row.innate_return_mean = score / 2;
  row.episode_tics_mean = score * 10;
  row.agent_steps_per_s = rate;
  row.metrics = {metric};
  row.needs = {need, 1 - need};
  return row;
}

std::vector<double> summed(const std::vector<ProgressRow>& rows) {
  std::vector<double> total;
  for (const ProgressRow& r : rows) {
    const std::vector<double> s = row_sums(r);
    if (total.empty()) total.assign(s.size(), 0.0);
    for (std::size_t i = 0; i < s.size(); ++i) total[i] += s[i];
  }
  return total;
}

TEST(WorldRow, SumsCountsAndRatesAndAveragesEpisodeMeansOverTheRanksWithEpisodes) {
  const ProgressRow a = row_of(1000, 6, 12.0, 900.0, 0.5, 0.25);
  const ProgressRow b = row_of(1000, 4, 8.0, 700.0, 1.5, 0.75);
  const ProgressRow row = world_row(summed({a, b}), 2, 1, 2);
  EXPECT_EQ(row.env_steps, 2000);
  EXPECT_EQ(row.frames, 8000);
  EXPECT_EQ(row.episodes, 10);
  EXPECT_DOUBLE_EQ(row.score_mean, 10.0);
  EXPECT_DOUBLE_EQ(row.innate_return_mean, 5.0);
  EXPECT_DOUBLE_EQ(row.episode_tics_mean, 100.0);
  EXPECT_DOUBLE_EQ(row.agent_steps_per_s, 1600.0);
  ASSERT_EQ(row.metrics.size(), 1U);
  EXPECT_DOUBLE_EQ(row.metrics[0], 1.0);
  ASSERT_EQ(row.needs.size(), 2U);
  EXPECT_DOUBLE_EQ(row.needs[0], 0.5);
  EXPECT_DOUBLE_EQ(row.needs[1], 0.5);
}

TEST(WorldRow, ARankWithoutAnEpisodeDoesNotPullTheMeansToZero) {
  const ProgressRow ended = row_of(300, 2, 9.0, 100.0, 0.0, 0.5);
  ProgressRow none = row_of(300, 0, 0.0, 100.0, 0.0, 0.5);
  const ProgressRow row = world_row(summed({ended, none}), 2, 1, 2);
  EXPECT_EQ(row.episodes, 2);
  EXPECT_DOUBLE_EQ(row.score_mean, 9.0);
  const ProgressRow empty = world_row(summed({none, none}), 2, 1, 2);
  EXPECT_EQ(empty.episodes, 0);
  EXPECT_DOUBLE_EQ(empty.score_mean, 0.0);
}

TEST(WorldRow, AOneRankWorldGivesTheRowBack) {
  const ProgressRow a = row_of(640, 3, 4.5, 321.0, 0.125, 0.375);
  const ProgressRow row = world_row(row_sums(a), 1, 1, 2);
  EXPECT_EQ(row.env_steps, a.env_steps);
  EXPECT_EQ(row.episodes, a.episodes);
  EXPECT_EQ(row.score_mean, a.score_mean);
  EXPECT_EQ(row.metrics, a.metrics);
  EXPECT_EQ(row.needs, a.needs);
}

TEST(WorldRow, SumsOfAnotherLayoutAreRefused) {
  const ProgressRow a = row_of(640, 3, 4.5, 321.0, 0.125, 0.375);
  EXPECT_THROW(world_row(row_sums(a), 1, 2, 2), std::invalid_argument);
  EXPECT_THROW(world_row(row_sums(a), 0, 1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace ivrl::agents
