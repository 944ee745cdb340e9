// The training log's rolling means: over the last 100 episodes, and no score before the first one ends.

#include "agents/training_log.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ivrl::agents {
namespace {

TEST(RecentMean, IsTheMeanOfTheLastHundredAndNanBeforeAny) {
  RecentMean mean;
  EXPECT_TRUE(std::isnan(mean.mean()));
  for (int i = 1; i <= 150; ++i) mean.push(i);
  EXPECT_DOUBLE_EQ(mean.mean(), 100.5);  // 51 .. 150
  EXPECT_EQ(mean.values().size(), 100u);
}

// A row before any episode ended says so (nan in progress.csv), rather than a score of 0 that reads as one.
TEST(TrainingLog, ARowBeforeTheFirstEpisodeEndsHasNoScore) {
  TrainingLog log(2, 4);
  const float weights[] = {0.25F, 0.75F};
  log.add_weights(weights);
  const ProgressRow before = log.row(64);
  EXPECT_TRUE(std::isnan(before.score_mean));
  EXPECT_TRUE(std::isnan(before.innate_return_mean));
  EXPECT_TRUE(std::isnan(before.episode_tics_mean));
  EXPECT_EQ(before.frames, 256);
  ASSERT_EQ(before.needs.size(), 2u);
  EXPECT_DOUBLE_EQ(before.needs[1], 0.75);
  log.end_episode(7, 2, 300);
  log.end_episode(-1, 0, 100);
  const ProgressRow after = log.row(128);
  EXPECT_DOUBLE_EQ(after.score_mean, 3);
  EXPECT_DOUBLE_EQ(after.innate_return_mean, 1);
  EXPECT_DOUBLE_EQ(after.episode_tics_mean, 200);
  EXPECT_EQ(after.episodes, 2);
}

}  // namespace
}  // namespace ivrl::agents
