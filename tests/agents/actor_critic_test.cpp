// The actor-critic agent: what it stores as rewards, how it acts, and the direction of its updates
// (policy toward positive advantages, needs weights toward the utility the advantage favours).

#include "agents/actor_critic.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <cstdio>

#include "envs/cartpole.h"
#include "tests/agents/nan_from_another_rank.h"

namespace ivrl::agents {
namespace {

AcConfig config(const std::string& method, bool innate) {
  AcConfig c;
  c.method = method;
  c.innate = innate;
  c.optimizer = "adam";
  c.hidden = 16;
  c.mlp_hidden = {16};
  c.ent_coef = 0;
  c.max_grad_norm = 0;
  return c;
}

// A rollout of T = 4 steps × N = 2 envs of random CartPole-sized observations, all taking `action`, whose
// rewards (K = rewards.size()) are the same every step, with zero values: every advantage is positive
// where the reward is.
RolloutBuffer rollout(const std::vector<float>& reward, int action) {
  RolloutBufferOptions options;
  options.steps = 4;
  options.num_envs = 2;
  options.obs_shape = {4};
  options.num_utilities = static_cast<int>(reward.size());
  options.num_weights = reward.size() > 1 ? options.num_utilities : 0;  // the IV agents store uniform weights
  RolloutBuffer buffer(options);
  torch::manual_seed(7);
  const torch::Tensor obs = torch::randn({4, 2, 4});
  const auto k = static_cast<std::int64_t>(reward.size());
  for (int t = 0; t < 4; ++t) {
    // The acting log-probs: the initial policy is uniform over 2 actions to within 1% (see ActorCritic's tests).
    const torch::Tensor log_probs = torch::full({2}, std::log(0.5F));
    buffer.add(t, obs[t], torch::full({2}, action, torch::kInt64), log_probs, torch::zeros({2, k}),
               torch::tensor(reward).expand({2, k}), torch::zeros({2}), torch::zeros({2}), torch::zeros({2, k}),
               k > 1 ? torch::full({2, k}, 1.F / static_cast<float>(k)) : torch::Tensor());
  }
  buffer.compute(torch::zeros({2, k}), 0.9, 1.0);
  return buffer;
}

// Mean needs weights (IV) over the rollout's observations.
torch::Tensor mean_weights(ActorCriticAgent& agent, const RolloutBuffer& buffer) {
  return agent.act(buffer.obs().flatten(0, 1), true).weights.mean(0);
}

TEST(ActorCriticAgent, StoresUtilitiesForInnateAndFixedWeightSumsForBaselines) {
  const envs::CartPole cartpole;
  ActorCriticAgent innate(cartpole.spec(), config("a2c", true), torch::kCPU, 1);
  ActorCriticAgent baseline(cartpole.spec(), config("a2c", false), torch::kCPU, 1);
  AcConfig native_config = config("a2c", false);
  native_config.reward = "native";
  ActorCriticAgent native(cartpole.spec(), native_config, torch::kCPU, 1);
  const float u[3] = {1.F, 0.5F, 0.25F};
  float out[3] = {0, 0, 0};
  EXPECT_EQ(innate.value_outputs(), 3);
  innate.reward(7.F, u, out);
  EXPECT_FLOAT_EQ(out[0], 1.F);
  EXPECT_FLOAT_EQ(out[1], 0.5F);
  EXPECT_FLOAT_EQ(out[2], 0.25F);
  EXPECT_EQ(baseline.value_outputs(), 1);
  baseline.reward(7.F, u, out);
  EXPECT_FLOAT_EQ(out[0], 0.25F * 1.75F);
  native.reward(7.F, u, out);
  EXPECT_FLOAT_EQ(out[0], 7.F);
}

TEST(ActorCriticAgent, ActsWithLogProbsOfTheChosenActionsAndFixedWeightsForBaselines) {
  const envs::CartPole cartpole;
  ActorCriticAgent agent(cartpole.spec(), config("ppo", false), torch::kCPU, 3);
  const torch::Tensor obs = torch::randn({64, 4});
  const AcAction sampled = agent.act(obs);
  ASSERT_EQ(sampled.actions.size(), 64U);
  EXPECT_EQ(sampled.values.sizes(), torch::IntArrayRef({64, 1}));
  EXPECT_TRUE(torch::allclose(sampled.weights, torch::full({64, 3}, 0.25)));
  int ones = 0;
  for (std::size_t i = 0; i < 64; ++i) {
    ASSERT_TRUE(sampled.actions[i] == 0 || sampled.actions[i] == 1);
    ones += sampled.actions[i];
    // The initial policy is near uniform over 2 actions.
    EXPECT_NEAR(sampled.log_probs[static_cast<std::int64_t>(i)].item<float>(), std::log(0.5F), 0.05);
  }
  EXPECT_GT(ones, 10);  // sampled, not always the same action
  EXPECT_LT(ones, 54);
  // Same seed, same observations: the same samples.
  ActorCriticAgent again(cartpole.spec(), config("ppo", false), torch::kCPU, 3);
  EXPECT_EQ(again.act(obs).actions, sampled.actions);
}

// In a world, an update whose averaged gradients carry another rank's NaN reports a NaN loss here too.
TEST(ActorCriticAgent, AnotherRanksNanMakesTheLossNan) {
  testing::NanFromAnotherRank world;
  const envs::CartPole cartpole;
  ActorCriticAgent agent(cartpole.spec(), config("ppo", false), torch::kCPU, 5);
  const RolloutBuffer buffer = rollout({1.F}, 1);
  EXPECT_TRUE(std::isfinite(agent.update(buffer, 0.0).loss));
  agent.set_gradient_reducer(&world);
  EXPECT_TRUE(std::isnan(agent.update(buffer, 0.0).loss));
}

TEST(ActorCriticAgent, A2cUpdateMakesThePositiveAdvantageActionMoreLikely) {
  const envs::CartPole cartpole;
  AcConfig c = config("a2c", false);
  c.lr = 0.01;
  ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
  const RolloutBuffer buffer = rollout({1.F}, 1);
  const torch::Tensor obs = buffer.obs().flatten(0, 1);
  const auto greedy_ones = [&] {
    int ones = 0;
    for (const int a : agent.act(obs, true).actions) ones += a;
    return ones;
  };
  for (int i = 0; i < 20; ++i) agent.update(buffer, 0.0);
  EXPECT_EQ(greedy_ones(), 8);  // action 1 is now the most probable on every observation
}

TEST(ActorCriticAgent, PpoReportsKlAndClipFractionAndFollowsTheAdvantage) {
  const envs::CartPole cartpole;
  AcConfig c = config("ppo", false);
  c.lr = 0.01;
  c.epochs = 10;
  c.minibatches = 2;
  c.normalize_advantage = false;  // every advantage has the same sign here; normalising would cancel it
  ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
  const RolloutBuffer buffer = rollout({1.F}, 0);
  const AcMetrics metrics = agent.update(buffer, 0.0);
  EXPECT_GT(metrics.approx_kl, 0.0);
  EXPECT_GT(metrics.clip_fraction, 0.0);
  EXPECT_LE(metrics.clip_fraction, 1.0);
  EXPECT_DOUBLE_EQ(metrics.lr, 0.01);
  for (const int a : agent.act(buffer.obs().flatten(0, 1), true).actions) EXPECT_EQ(a, 0);
}

// The parameters after an IV-PPO update whose gradients are taken in `chunks` chunks on `threads` torch threads.
std::vector<torch::Tensor> parameters_after_update(int chunks, int threads) {
  torch::set_num_threads(threads);
  const envs::CartPole cartpole;
  AcConfig c = config("ppo", true);
  c.epochs = 2;
  c.minibatches = 2;
  c.update_chunks = chunks;
  ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
  agent.update(rollout({1.F, 0.F, 2.F}, 1), 0.0);
  std::vector<torch::Tensor> params;
  for (const torch::Tensor& p : agent.network().parameters()) params.push_back(p.detach().clone());
  return params;
}

TEST(ActorCriticAgent, UpdateChunksGiveTheSameParametersForAnyTorchThreadCount) {
  const int before = torch::get_num_threads();
  const std::vector<torch::Tensor> one_thread = parameters_after_update(4, 1);
  const std::vector<torch::Tensor> two_threads = parameters_after_update(4, 2);
  const std::vector<torch::Tensor> one_pass = parameters_after_update(1, 2);
  torch::set_num_threads(before);
  ASSERT_EQ(one_thread.size(), two_threads.size());
  for (std::size_t p = 0; p < one_thread.size(); ++p) {
    EXPECT_TRUE(torch::equal(one_thread[p], two_threads[p])) << "parameter " << p;
    // The chunks' gradients add up to the one pass's, to rounding.
    EXPECT_TRUE(torch::allclose(one_thread[p], one_pass[p], 1e-4, 1e-6)) << "parameter " << p;
  }
}

TEST(ActorCriticAgent, AnnealingScalesTheLearningRate) {
  const envs::CartPole cartpole;
  AcConfig c = config("a2c", false);
  c.anneal_lr = true;
  c.lr = 0.004;
  ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
  const RolloutBuffer buffer = rollout({1.F}, 0);
  EXPECT_DOUBLE_EQ(agent.update(buffer, 0.75).lr, 0.001);
}

// With anneal_ent_coef a quarter of the way from the end, the bonus is a quarter of ent_coef: the update's loss
// is bit for bit that of an agent configured with ent_coef / 4, and differs from the unannealed one's.
TEST(ActorCriticAgent, AnnealingScalesTheEntropyBonus) {
  const envs::CartPole cartpole;
  const RolloutBuffer buffer = rollout({1.F}, 0);
  // The loss of a fresh agent's first update (taken before its step, so only the entropy term differs).
  const auto update_loss = [&](double ent_coef, bool anneal, double progress) {
    AcConfig c = config("a2c", false);
    c.ent_coef = ent_coef;
    c.anneal_ent_coef = anneal;
    ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
    return agent.update(buffer, progress).loss;
  };
  const double annealed = update_loss(0.5, true, 0.75);
  EXPECT_DOUBLE_EQ(annealed, update_loss(0.125, false, 0.75));
  EXPECT_NE(annealed, update_loss(0.5, false, 0.75));
  EXPECT_DOUBLE_EQ(update_loss(0.5, true, 1.0), update_loss(0.0, false, 1.0));
}

// The acceptance check on the needs gradient: with an advantage that favours one utility, one needs update
// moves weight toward it (and away from the others), whichever utility it is.
TEST(ActorCriticAgent, OneNeedsUpdateMovesWeightTowardTheFavouredUtility) {
  const envs::CartPole cartpole;
  for (const std::string method : {"a2c", "ppo"}) {
    for (int favoured = 0; favoured < 3; ++favoured) {
      AcConfig c = config(method, true);
      c.needs_lr = 0.01;
      c.lr = 1e-6;
      c.critic_lr = 1e-6;
      c.epochs = 1;
      c.minibatches = 1;
      ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 11);
      std::vector<float> reward(3, 0.F);
      reward[static_cast<std::size_t>(favoured)] = 1.F;
      const RolloutBuffer buffer = rollout(reward, 0);
      const torch::Tensor before = mean_weights(agent, buffer);
      const AcMetrics metrics = agent.update(buffer, 0.0);
      const torch::Tensor after = mean_weights(agent, buffer);
      EXPECT_LT(metrics.needs_loss, 0.0) << method;  // −π·(w·A) with A > 0 on the favoured utility
      for (int k = 0; k < 3; ++k) {
        if (k == favoured) {
          EXPECT_GT(after[k].item<float>(), before[k].item<float>()) << method << " favoured " << favoured;
        } else {
          EXPECT_LT(after[k].item<float>(), before[k].item<float>())
              << method << " favoured " << favoured << " k " << k;
        }
      }
    }
  }
}

// Issue 12 bug 5: IV-PPO's surrogate scores each action with w·A for the weights w the agent acted with, not
// the needs head's current output. Here it acted with w = [1, 0, 0] while the needs head gives about a third
// each, on rewards [1, −3, 0]: with the acting weights the advantage is +A₀ (loss −mean A₀ = −2.26225), with the
// current ones it would be about (1 − 3)/3·A₀ (loss ≈ +1.5), the opposite sign.
TEST(ActorCriticAgent, IvPpoScoresActionsWithTheWeightsItActedWith) {
  const envs::CartPole cartpole;
  AcConfig c = config("ppo", true);
  c.epochs = 1;
  c.minibatches = 1;
  c.normalize_advantage = false;
  ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 13);
  RolloutBufferOptions options;
  options.steps = 4;
  options.num_envs = 2;
  options.obs_shape = {4};
  options.num_utilities = 3;
  options.num_weights = 3;
  RolloutBuffer buffer(options);
  torch::manual_seed(7);
  const torch::Tensor obs = torch::randn({4, 2, 4});
  const torch::Tensor acted_with = torch::tensor({1.F, 0.F, 0.F}).expand({2, 3});
  for (int t = 0; t < 4; ++t) {
    const AcAction a = agent.act(obs[t]);            // its own log-probs: every ratio is 1 in the first step
    EXPECT_LT(a.weights.max().item<float>(), 0.5F);  // the needs head is far from [1, 0, 0]
    buffer.add(t, obs[t], torch::tensor(a.actions, torch::kInt64), a.log_probs, torch::zeros({2, 3}),
               torch::tensor({1.F, -3.F, 0.F}).expand({2, 3}), torch::zeros({2}), torch::zeros({2}),
               torch::zeros({2, 3}), acted_with);
  }
  buffer.compute(torch::zeros({2, 3}), 0.9, 1.0);
  // A₀ per step, back from the end: 1, 1.9, 2.71, 3.439 (γ = 0.9, zero values); their mean is 2.26225.
  EXPECT_NEAR(agent.update(buffer, 0.0).policy_loss, -2.26225, 1e-4);
}

// Issue 12 bug 2: `entropy_reduction: sum` puts the bonus on the batch's summed entropy (the reference A2C's
// −0.001·Σ_t H), B = T·N = 8 times the mean form. Zero rewards and advantages and no critic term leave
// the loss exactly −ent_coef·H (mean) or −ent_coef·8·H (sum), H the batch's mean entropy.
TEST(ActorCriticAgent, TheEntropyBonusIsOnTheMeanOrTheSum) {
  const envs::CartPole cartpole;
  for (const std::string reduction : {"mean", "sum"}) {
    AcConfig c = config("a2c", false);
    c.ent_coef = 0.5;
    c.entropy_reduction = reduction;
    c.vf_coef = 0;  // the critic's own predictions are not 0
    ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 5);
    const AcMetrics m = agent.update(rollout({0.F}, 0), 0.0);
    EXPECT_NEAR(m.entropy, std::log(2.0), 0.01) << reduction;  // near-uniform over 2 actions
    EXPECT_NEAR(m.loss, -0.5 * (reduction == "sum" ? 8.0 : 1.0) * m.entropy, 1e-6) << reduction;
  }
}

// A recurrent PPO update replays each env's sequence from the rollout's start state, zeroing the state where
// an episode starts: before its first gradient step its log-probs are the acting ones (approximate KL 0). An
// acting loop that carried the states across the episode ends is told apart (the initial policy is near
// uniform, so its KL is small, but not 0).
TEST(ActorCriticAgent, RecurrentPpoReplaysTheActingSequencesFromTheirStartStates) {
  const envs::CartPole cartpole;
  for (const bool forget : {true, false}) {
    AcConfig c = config("ppo", false);
    c.gru = 8;
    c.epochs = 1;
    c.minibatches = 1;
    ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 21);
    EXPECT_TRUE(agent.recurrent());
    EXPECT_THROW(agent.act(torch::zeros({3, 4})), std::invalid_argument) << "no state";
    RolloutBufferOptions options;
    options.steps = 6;
    options.num_envs = 3;
    options.obs_shape = {4};
    options.state_size = 8;
    RolloutBuffer buffer(options);
    torch::manual_seed(9);
    const torch::Tensor obs = torch::randn({6, 3, 4}) * 3;
    torch::Tensor state = torch::randn({3, 8}).tanh();  // the envs are mid-episode
    buffer.record_state(state);
    for (int t = 0; t < 6; ++t) {
      const torch::Tensor before = state.clone();
      const torch::Tensor values = agent.values(obs[t], state);
      EXPECT_TRUE(torch::equal(state, before)) << "values() leaves the state";
      const AcAction a = agent.act(obs[t], false, &state);
      EXPECT_FALSE(torch::equal(state, before)) << "act() moves it";
      EXPECT_TRUE(torch::equal(a.values, values));
      // env 0's episode ends at t 1, env 1's at t 2
      const torch::Tensor term = torch::tensor({t == 1 ? 1.F : 0.F, t == 2 ? 1.F : 0.F, 0.F});
      buffer.add(t, obs[t], torch::tensor(a.actions, torch::kInt64), a.log_probs, a.values, torch::ones({3, 1}), term,
                 torch::zeros({3}), torch::zeros({3, 1}));
      if (forget && t == 1) agent.begin_episodes(state, 3, {1, 0, 0});
      if (forget && t == 2) agent.begin_episodes(state, 3, {0, 1, 0});
    }
    buffer.compute(torch::zeros({3, 1}), 0.9, 0.95);
    const AcMetrics m = agent.update(buffer, 0.0);
    std::fprintf(stderr, "state %s at the episode end: approx KL %.3g\n", forget ? "zeroed" : "kept", m.approx_kl);
    if (forget) {
      EXPECT_LT(m.approx_kl, 1e-12);  // measured: 0
      EXPECT_EQ(m.clip_fraction, 0.0);
    } else {
      EXPECT_GT(m.approx_kl, 1e-9);  // measured: 7e-8
    }
  }
}

TEST(ActorCriticAgent, BeginEpisodesZeroesTheStartingEnvsStates) {
  const envs::CartPole cartpole;
  AcConfig c = config("a2c", true);
  c.gru = 4;
  const ActorCriticAgent agent(cartpole.spec(), c, torch::kCPU, 1);
  torch::Tensor state;
  agent.begin_episodes(state, 3, {1});
  EXPECT_TRUE(torch::equal(state, torch::zeros({3, 4})));
  state.fill_(2);
  agent.begin_episodes(state, 3, {0, 1, 0});
  EXPECT_TRUE(torch::equal(state, torch::tensor({{2.F, 2.F, 2.F, 2.F}, {0.F, 0.F, 0.F, 0.F}, {2.F, 2.F, 2.F, 2.F}})));
  agent.begin_episodes(state, 2, {});
  EXPECT_TRUE(torch::equal(state, torch::zeros({2, 4}))) << "another number of envs starts afresh";
  EXPECT_FALSE(ActorCriticAgent(cartpole.spec(), config("a2c", true), torch::kCPU, 1).initial_state(3).defined());
}

}  // namespace
}  // namespace ivrl::agents
