#include "agents/progress_columns.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "envs/cartpole.h"

namespace ivrl::agents {
namespace {

TEST(ProgressColumns, CountersThenMetricsThenOneNeedsColumnPerUtility) {
  const envs::EnvSpec spec = envs::CartPole().spec();
  const std::vector<std::string> columns = progress_columns(spec, {"loss", "entropy"}, "cartpole", "a2c");
  ASSERT_EQ(columns.size(), 7U + 2U + static_cast<std::size_t>(spec.num_utilities()));
  EXPECT_EQ(columns[0], "env_steps");
  EXPECT_EQ(columns[6], "agent_steps_per_s");
  EXPECT_EQ(columns[7], "loss");
  EXPECT_EQ(columns[9], "needs_" + spec.utility_names()[0]);

  ProgressRow row;
  row.env_steps = 40;
  row.frames = 160;
  row.episodes = 2;
  row.score_mean = 1.5;
  row.innate_return_mean = 0.5;
  row.episode_tics_mean = 20;
  row.agent_steps_per_s = 1000;
  row.metrics = {0.25, 0.6};
  row.needs = std::vector<double>(static_cast<std::size_t>(spec.num_utilities()), 0.25);
  const std::vector<double> values = progress_values(row);
  ASSERT_EQ(values.size(), columns.size());
  EXPECT_EQ(values[0], 40);
  EXPECT_EQ(values[1], 160);
  EXPECT_EQ(values[8], 0.6);
  EXPECT_EQ(values.back(), 0.25);
}

TEST(ProgressColumns, AUtilityNamedLikeAMetricIsRefused) {
  const envs::EnvSpec spec = envs::CartPole().spec();
  const std::string clash = "needs_" + spec.utility_names()[0];
  try {
    progress_columns(spec, {clash}, "my.yaml", "ppo");
    ADD_FAILURE() << "accepted two columns of one name";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("env my.yaml: its utility '" + spec.utility_names()[0] + "'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ivrl::agents
