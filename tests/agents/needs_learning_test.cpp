// A learning test that catches a sign or weighting error in the needs: on the `lure` env (envs/lure.h) one
// utility is harmful. IV-A2C and IV-PPO must learn to work every step (greedy score ≥ 19 of 20) and to give
// the lure utility a low weight (≤ 0.2 in the last logged needs); a random policy scores about 1, and an agent
// whose needs chase the lure scores about 1 too. IV-DQN has no needs loss (its needs head learns only through
// Q = U·w), so, as the paper observes on its scenarios, its weights do not move toward the useful utility
// (measured here: 0.25–0.88 on the lure after 20k steps); it must still learn the native return, which a sign
// error in w·u would break. Seeds 1, 2, 3; at least 2 must pass, as for the CartPole tests.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "agents/train_config.h"
#include "agents/training_loop.h"
#include "envs/lure.h"
#include "networks/device.h"

namespace ivrl::agents {
namespace {

TrainConfig lure_config(const std::string& algo, std::uint64_t seed) {
  TrainConfig c;
  c.algo = algo;
  c.env.name = "lure";
  c.seed = seed;
  c.num_envs = 8;
  c.log_interval = 1000;
  c.steps = algo == "iv-dqn" ? 20000 : 40000;
  c.ac.n_steps = 20;
  c.ac.mlp_hidden = {32};
  c.ac.hidden = 0;
  c.ac.lr = 1e-3;
  c.ac.ent_coef = 0.01;
  c.ac.epochs = 4;
  c.ac.minibatches = 4;
  c.dqn.mlp_hidden = {32};
  c.dqn.hidden = 0;
  c.dqn.lr = 1e-3;
  c.dqn.buffer_size = 20000;
  c.dqn.learning_starts = 1000;
  c.dqn.batch_size = 64;
  c.dqn.target_update_interval = 500;
  c.dqn.epsilon_fraction = 0.3;
  c.apply_algorithm();
  return c;
}

struct LureResult {
  double greedy_score = 0;
  double lure_weight = 1;
};

LureResult train_on_lure(const std::string& algo, std::uint64_t seed) {
  networks::configure_torch(1);
  const TrainConfig config = lure_config(algo, seed);
  const std::unique_ptr<TrainingLoop> loop = make_training_loop(config, envs::Lure().spec(), torch::kCPU);
  LureResult result;
  LoopHooks hooks;
  hooks.log = [&](const ProgressRow& row) {
    if (row.needs.size() == 2) result.lure_weight = row.needs[1];
  };
  loop->run(hooks);
  const envs::EpisodeLog eval = loop->evaluate(10, seed);
  result.greedy_score = eval.size() > 0 ? eval.summarize()[0].mean : 0;
  return result;
}

void expect_needs_avoid_the_lure(const std::string& algo, bool weights_must_fall) {
  int passed = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    const LureResult r = train_on_lure(algo, seed);
    std::fprintf(stderr, "%s seed %llu: greedy score %.2f, lure weight %.3f\n", algo.c_str(),
                 static_cast<unsigned long long>(seed), r.greedy_score, r.lure_weight);
    passed += r.greedy_score >= 19.0 && (!weights_must_fall || r.lure_weight <= 0.2);
  }
  EXPECT_GE(passed, 2) << algo;
}

TEST(NeedsLearning, IvA2cLearnsALowWeightForTheHarmfulUtility) {
  expect_needs_avoid_the_lure("iv-a2c", true);
}
TEST(NeedsLearning, IvPpoLearnsALowWeightForTheHarmfulUtility) {
  expect_needs_avoid_the_lure("iv-ppo", true);
}
TEST(NeedsLearning, IvDqnLearnsTheNativeReturnDespiteTheLure) {
  expect_needs_avoid_the_lure("iv-dqn", false);
}

}  // namespace
}  // namespace ivrl::agents
