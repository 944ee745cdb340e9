// DqnAgent's pieces: ε schedules, rewards, acting, target updates and the TD targets of each variant.

#include "agents/dqn.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "envs/cartpole.h"
#include "tests/agents/nan_from_another_rank.h"

namespace ivrl::agents {
namespace {

// 4 stacked 84x84 gray frames, 3 actions, 4 utilities.
envs::EnvSpec pixel_spec() {
  envs::EnvSpec spec;
  spec.obs_type = envs::ObsType::kPixels;
  spec.obs_shape = {4, 84, 84};
  spec.frame_stack = 4;
  spec.num_actions = 3;
  spec.utilities.resize(4);
  return spec;
}

DqnConfig small(bool innate = false) {
  DqnConfig config;
  config.innate = innate;
  config.mlp_hidden = {8};
  config.hidden = 0;
  config.lr = 0.01;
  return config;
}

TEST(Dqn, EpsilonByStepsIsLinearThenFlat) {
  DqnConfig config = small();
  config.epsilon_start = 1.0;
  config.epsilon_end = 0.1;
  config.epsilon_fraction = 0.5;
  DqnAgent agent(envs::CartPole().spec(), config, torch::kCPU, 0);
  EXPECT_DOUBLE_EQ(agent.epsilon(0, 0, 1000), 1.0);
  EXPECT_DOUBLE_EQ(agent.epsilon(250, 0, 1000), 0.55);
  EXPECT_DOUBLE_EQ(agent.epsilon(500, 0, 1000), 0.1);
  EXPECT_DOUBLE_EQ(agent.epsilon(900, 0, 1000), 0.1);
}

TEST(Dqn, EpsilonByEpisodesFollowsTheReferenceFormula) {
  DqnConfig config = small();
  config.epsilon_schedule = "episodes";
  config.epsilon_start = 0.99;
  config.epsilon_end = 0.01;
  config.epsilon_episodes = 100;
  DqnAgent agent(envs::CartPole().spec(), config, torch::kCPU, 0);
  EXPECT_NEAR(agent.epsilon(123, 0, 1000), 0.99, 1e-12);
  EXPECT_NEAR(agent.epsilon(0, 100, 1000), 0.01 + 0.98 * std::exp(-1.0), 1e-12);
}

TEST(Dqn, RewardIsWeightedUtilitiesOrNative) {
  const float u[3] = {1.F, 0.5F, -2.F};
  const float w[3] = {0.2F, 0.3F, 0.5F};
  DqnAgent innate(envs::CartPole().spec(), small(true), torch::kCPU, 0);
  EXPECT_FLOAT_EQ(innate.reward(7.F, u, w), 0.2F + 0.15F - 1.F);
  DqnConfig native = small();
  native.reward = "native";
  EXPECT_FLOAT_EQ(DqnAgent(envs::CartPole().spec(), native, torch::kCPU, 0).reward(7.F, u, w), 7.F);
}

TEST(Dqn, ActingReturnsTheWeightsUsed) {
  DqnAgent baseline(envs::CartPole().spec(), small(), torch::kCPU, 0);
  const torch::Tensor obs = torch::randn({5, 4});
  const Acting fixed = baseline.act(obs, 0.5);
  ASSERT_EQ(fixed.actions.size(), 5U);
  EXPECT_TRUE(torch::allclose(fixed.weights, torch::full({5, 3}, 0.25)));
  DqnAgent iv(envs::CartPole().spec(), small(true), torch::kCPU, 0);
  const Acting greedy = iv.act(obs, 0.0);
  const Acting random = iv.act(obs, 1.0);
  EXPECT_TRUE(torch::allclose(greedy.weights.sum(1), torch::ones({5})));
  EXPECT_TRUE(torch::allclose(random.weights.sum(1), torch::ones({5})));
  EXPECT_FALSE(torch::allclose(greedy.weights, random.weights));  // exploration draws its own weights
  // What a run logs as the needs is W(s) whatever the exploration drew (ε = 1: every weight random).
  EXPECT_TRUE(torch::equal(random.logged_needs(), greedy.weights));
  EXPECT_TRUE(torch::equal(greedy.logged_needs(), greedy.weights));
  const torch::Tensor q = iv.q_values(obs);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(greedy.actions[static_cast<std::size_t>(i)], q[i].argmax().item<int>());
}

ReplayBatch batch_of(int n) {
  ReplayBatch batch;
  batch.obs = torch::randn({n, 4});
  batch.next_obs = torch::randn({n, 4});
  batch.actions = torch::randint(0, 2, {n}, torch::kInt64);
  batch.returns = torch::ones({n});
  batch.discount = torch::full({n}, 0.9);
  return batch;
}

TEST(Dqn, TargetsUseTheTargetNetworkAndDoubleQPicksWithTheOnlineOne) {
  for (const bool double_q : {false, true}) {
    DqnConfig config = small();
    config.double_q = double_q;
    DqnAgent agent(envs::CartPole().spec(), config, torch::kCPU, 1);
    const ReplayBatch batch = batch_of(16);
    const torch::Tensor before_next = agent.q_values(batch.next_obs);  // target net == online net now
    const torch::Tensor expected =
        batch.returns + batch.discount * std::get<0>(before_next.max(1));  // both variants agree at a copy
    const DqnMetrics metrics = agent.update(batch);
    EXPECT_NEAR(metrics.target_mean, expected.mean().item<double>(), 1e-5) << double_q;
  }
}

// In a world, an update whose averaged gradients are not finite reports a NaN loss on every rank, also on one
// whose own loss was finite, so all of them stop at the same step.
TEST(Dqn, AnotherRanksNanMakesTheLossNan) {
  DqnAgent agent(envs::CartPole().spec(), small(true), torch::kCPU, 2);
  EXPECT_TRUE(std::isfinite(agent.update(batch_of(8)).loss));
  testing::NanFromAnotherRank world;
  agent.set_gradient_reducer(&world);
  EXPECT_TRUE(std::isnan(agent.update(batch_of(8)).loss));
}

TEST(Dqn, UpdatesReduceTheTdErrorOnAFixedBatch) {
  DqnAgent agent(envs::CartPole().spec(), small(true), torch::kCPU, 2);
  ReplayBatch batch = batch_of(32);
  batch.discount = torch::zeros({32});  // targets = returns: a pure regression
  const double first = agent.update(batch).loss;
  double last = first;
  for (int i = 0; i < 200; ++i) last = agent.update(batch).loss;
  EXPECT_LT(last, first * 0.1);
}

TEST(Dqn, HardTargetUpdateCopiesTheOnlineNetwork) {
  DqnAgent agent(envs::CartPole().spec(), small(), torch::kCPU, 3);
  const ReplayBatch batch = batch_of(8);
  for (int i = 0; i < 20; ++i) agent.update(batch);  // online moves away from the target
  const torch::Tensor online = agent.q_values(batch.next_obs);
  agent.update_target(1.0);
  // After a hard copy the target equals the online net: the 1-step target is r + γ max Q_online.
  ReplayBatch probe = batch;
  const double expected = (probe.returns + probe.discount * std::get<0>(online.max(1))).mean().item<double>();
  EXPECT_NEAR(agent.update(probe).target_mean, expected, 1e-5);
}

TEST(Dqn, TheLightCnnIsAnOptionForPixels) {
  const envs::EnvSpec spec = pixel_spec();
  const auto count = [&](const std::string& cnn, bool innate) {
    DqnConfig config;
    config.cnn = cnn;
    config.innate = innate;
    config.hidden = 256;
    DqnAgent agent(spec, config, torch::kCPU, 1);
    std::int64_t n = 0;
    for (const auto& p : agent.network().parameters()) n += p.numel();
    EXPECT_EQ(agent.act(torch::zeros({2, 4, 84, 84}, torch::kUInt8), 0.0).actions.size(), 2U);
    return n;
  };
  // Nature: convolutions 77,984 parameters, 3136 features into the 256-unit head (803,072) and 3 Q outputs
  // (771). Light (16@8x8/4, 32@4x4/2): convolutions 12,336 and 2592 features (663,808 + 771): a sixth of the
  // convolution work per frame.
  EXPECT_EQ(count("nature", false), 77984 + 803072 + 771);
  EXPECT_EQ(count("light", false), 12336 + 663808 + 771);
  EXPECT_LT(count("light", true), count("nature", true));
}

// dqn.trunk_fc closes the encoder with one layer that every head shares, so IV-DQN's needs and utility heads
// can be linear: the tuned presets' network (light CNN, a 256-unit trunk layer, hidden 0).
TEST(Dqn, TrunkFcIsSharedByTheHeads) {
  const envs::EnvSpec spec = pixel_spec();
  const auto count = [&](bool innate) {
    DqnConfig config;
    config.cnn = "light";
    config.trunk_fc = 256;
    config.hidden = 0;
    config.innate = innate;
    DqnAgent agent(spec, config, torch::kCPU, 1);
    std::int64_t n = 0;
    for (const auto& p : agent.network().parameters()) n += p.numel();
    const Acting acted = agent.act(torch::zeros({2, 4, 84, 84}, torch::kUInt8), 0.0);
    EXPECT_EQ(acted.actions.size(), 2U);
    EXPECT_EQ(acted.weights.sizes(), (torch::IntArrayRef{2, 4}));
    return n;
  };
  // Convolutions 12,336; trunk 2592 x 256 + 256 = 663,808; Q head 256 x 3 + 3 = 771.
  EXPECT_EQ(count(false), 12336 + 663808 + 771);
  // IV-DQN: the same trunk, needs head 256 x 4 + 4 = 1,028, utility head 256 x 12 + 12 = 3,084.
  EXPECT_EQ(count(true), 12336 + 663808 + 1028 + 3084);
}

}  // namespace
}  // namespace ivrl::agents
