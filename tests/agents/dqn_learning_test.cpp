// Learning tests: each DQN-family algorithm, with its CartPole preset and a fixed seed, must reach a mean
// greedy evaluation return of at least 195 over 20 episodes.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>

#include "agents/dqn_training.h"
#include "core/config.h"
#include "networks/device.h"
#include "tools/presets.h"

namespace ivrl::agents {
namespace {

// The shipped tuned CartPole preset of `algo`, seed 1.
TrainConfig cartpole(const std::string& algo) {
  TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  config.env.name = "cartpole";
  const auto preset = tools::preset_text("tuned", algo, "cartpole");
  EXPECT_TRUE(preset.has_value()) << algo;
  load_yaml_string(preset.value_or(""), "tuned__" + algo + "__cartpole.yaml", schema);
  config.seed = 1;
  config.log_interval = 5000;
  config.apply_algorithm();
  return config;
}

double train_and_evaluate(const std::string& algo, std::vector<double>* needs_first, std::vector<double>* needs_last) {
  networks::configure_torch(1);
  TrainConfig config = cartpole(algo);
  envs::CartPole probe;
  DqnAgent agent(probe.spec(), config.dqn, torch::kCPU, config.seed);
  const auto start = std::chrono::steady_clock::now();
  bool first = true;
  train_dqn(config, agent, [&](const ProgressRow& row) {
    if (first && needs_first != nullptr) *needs_first = row.needs;
    first = false;
    if (needs_last != nullptr) *needs_last = row.needs;
    std::printf("%s step %lld score %.1f eps %.3f loss %.4f q %.2f\n", algo.c_str(),
                static_cast<long long>(row.env_steps), row.score_mean, row.metrics[0], row.metrics[1], row.metrics[2]);
  });
  const envs::EpisodeLog log = evaluate(agent, config.env, 20, 0.0, config.seed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double mean = log.summarize()[0].mean;
  std::printf("%s: eval mean %.1f in %.1f s\n", algo.c_str(), mean, seconds);
  return mean;
}

TEST(DqnLearning, DqnSolvesCartPole) {
  EXPECT_GE(train_and_evaluate("dqn", nullptr, nullptr), 195.0);
}
TEST(DqnLearning, DoubleDqnSolvesCartPole) {
  EXPECT_GE(train_and_evaluate("double-dqn", nullptr, nullptr), 195.0);
}
TEST(DqnLearning, DuelingDqnSolvesCartPole) {
  EXPECT_GE(train_and_evaluate("dueling-dqn", nullptr, nullptr), 195.0);
}

TEST(DqnLearning, IvDqnSolvesCartPoleAndItsNeedsWeightsMove) {
  std::vector<double> first;
  std::vector<double> last;
  EXPECT_GE(train_and_evaluate("iv-dqn", &first, &last), 195.0);
  ASSERT_EQ(first.size(), 3U);
  ASSERT_EQ(last.size(), 3U);
  double moved = 0;
  for (std::size_t k = 0; k < 3; ++k) moved += std::abs(last[k] - first[k]);
  std::printf("iv-dqn needs: first %.3f %.3f %.3f, last %.3f %.3f %.3f\n", first[0], first[1], first[2], last[0],
              last[1], last[2]);
  EXPECT_GT(moved, 0.02);  // the needs weights the agent acts with are learned, not stuck at their init
}

}  // namespace
}  // namespace ivrl::agents
