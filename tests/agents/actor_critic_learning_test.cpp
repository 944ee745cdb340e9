// Learning tests: A2C, PPO, IV-A2C and IV-PPO, each with its shipped CartPole preset and a fixed seed, must
// reach a mean greedy evaluation return of at least 195 over 20 episodes.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "agents/actor_critic_training.h"
#include "core/config.h"
#include "envs/cartpole.h"
#include "networks/device.h"
#include "tools/presets.h"

namespace ivrl::agents {
namespace {

struct Outcome {
  double eval_mean = 0;
  std::vector<double> needs_first, needs_last;
};

Outcome train_and_evaluate(const std::string& algo) {
  networks::configure_torch(1);
  TrainConfig config;
  ConfigSchema schema;
  config.describe(schema);
  config.algo = algo;
  config.env.name = "cartpole";
  const auto preset = tools::preset_text("tuned", algo, "cartpole");
  EXPECT_TRUE(preset.has_value()) << algo;
  load_yaml_string(preset.value_or(""), "tuned__" + algo + "__cartpole.yaml", schema);
  config.seed = 1;
  config.apply_algorithm();

  const envs::CartPole probe;
  ActorCriticAgent agent(probe.spec(), config.ac, torch::kCPU, config.seed);
  const auto start = std::chrono::steady_clock::now();
  Outcome outcome;
  train_actor_critic(config, agent, [&](const ProgressRow& row) {
    if (outcome.needs_first.empty()) outcome.needs_first = row.needs;
    outcome.needs_last = row.needs;
    std::printf("%s step %lld score %.1f entropy %.3f value_loss %.4f ev %.2f needs %.3f %.3f %.3f\n", algo.c_str(),
                static_cast<long long>(row.env_steps), row.score_mean, row.metrics[4], row.metrics[2], row.metrics[5],
                row.needs[0], row.needs[1], row.needs[2]);
  });
  outcome.eval_mean = evaluate(agent, config.env, 20, /*greedy=*/true, config.seed).summarize()[0].mean;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: eval mean %.1f in %.1f s\n", algo.c_str(), outcome.eval_mean, seconds);
  return outcome;
}

TEST(ActorCriticLearning, A2cSolvesCartPole) {
  EXPECT_GE(train_and_evaluate("a2c").eval_mean, 195.0);
}
TEST(ActorCriticLearning, PpoSolvesCartPole) {
  EXPECT_GE(train_and_evaluate("ppo").eval_mean, 195.0);
}

void expect_needs_learned(const Outcome& outcome) {
  ASSERT_EQ(outcome.needs_first.size(), 3U);
  ASSERT_EQ(outcome.needs_last.size(), 3U);
  double moved = 0;
  for (std::size_t k = 0; k < 3; ++k) moved += std::abs(outcome.needs_last[k] - outcome.needs_first[k]);
  EXPECT_GT(moved, 0.02);  // the weights acted with are learned, not stuck at their near-uniform start
}

TEST(ActorCriticLearning, IvA2cSolvesCartPoleAndItsNeedsWeightsMove) {
  const Outcome outcome = train_and_evaluate("iv-a2c");
  EXPECT_GE(outcome.eval_mean, 195.0);
  expect_needs_learned(outcome);
}
TEST(ActorCriticLearning, IvPpoSolvesCartPoleAndItsNeedsWeightsMove) {
  const Outcome outcome = train_and_evaluate("iv-ppo");
  EXPECT_GE(outcome.eval_mean, 195.0);
  expect_needs_learned(outcome);
}

}  // namespace
}  // namespace ivrl::agents
