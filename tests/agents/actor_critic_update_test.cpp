// One actor-critic update against numbers computed by hand. Every weight of the network is zeroed, so each head
// outputs its bias whatever the observation: logits [0, ln 3] (π = [1/4, 3/4]), the value head's bias, and for
// the IV variants needs w = softmax(b_needs). The rollout has T = 2 steps of one env taking actions [0, 1] with
// γ = 0, so each advantage is r − V_stored and each return r.

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <string>
#include <vector>

#include "agents/actor_critic.h"
#include "agents/rollout_buffer.h"
#include "envs/cartpole.h"

namespace ivrl::agents {
namespace {

const double kLnQuarter = std::log(0.25);
const double kLnThreeQuarters = std::log(0.75);

AcConfig config(const std::string& method, bool innate) {
  AcConfig c;
  c.method = method;
  c.innate = innate;
  c.optimizer = "adam";
  c.hidden = 0;
  c.mlp_hidden = {8};
  c.ent_coef = 0;
  c.max_grad_norm = 0;
  c.epochs = 1;
  c.minibatches = 1;
  return c;
}

// Zeroes every weight of `net` and sets each named head's bias.
void set_biases(torch::nn::Module& net, const std::vector<std::pair<std::string, std::vector<float>>>& heads) {
  torch::NoGradGuard no_grad;
  for (auto& p : net.named_parameters()) p.value().zero_();
  for (const auto& [head, values] : heads) {
    bool found = false;
    for (auto& p : net.named_parameters()) {
      if (p.key().rfind(head, 0) == 0 && p.key().find("bias") != std::string::npos) {
        ASSERT_EQ(p.value().numel(), static_cast<std::int64_t>(values.size())) << p.key();
        p.value().copy_(torch::tensor(values));
        found = true;
      }
    }
    ASSERT_TRUE(found) << head;
  }
}

// Two steps of one env: actions [0, 1], the given acting log-probs, stored values, rewards and (IV) weights.
RolloutBuffer rollout(const std::vector<float>& log_probs, const std::vector<std::vector<float>>& values,
                      const std::vector<std::vector<float>>& rewards,
                      const std::vector<std::vector<float>>& weights = {}) {
  const auto v = static_cast<std::int64_t>(values[0].size());
  RolloutBufferOptions options;
  options.steps = 2;
  options.num_envs = 1;
  options.obs_shape = {4};
  options.num_utilities = static_cast<int>(v);
  options.num_weights = weights.empty() ? 0 : static_cast<int>(weights[0].size());
  RolloutBuffer buffer(options);
  for (int t = 0; t < 2; ++t) {
    const auto i = static_cast<std::size_t>(t);
    buffer.record_action(t, torch::randn({1, 4}), torch::tensor({static_cast<std::int64_t>(t)}),
                         torch::tensor({log_probs[i]}), torch::tensor(values[i]).view({1, v}),
                         weights.empty() ? torch::Tensor() : torch::tensor(weights[i]).view({1, -1}));
    buffer.record_outcome(t, torch::tensor(rewards[i]).view({1, v}), torch::zeros({1}), torch::zeros({1}),
                          torch::zeros({1, v}));
  }
  buffer.compute(torch::zeros({1, v}), /*gamma=*/0.0, /*lambda=*/1.0);
  return buffer;
}

const std::vector<float> kLogits = {0.F, std::log(3.F)};

TEST(ActorCriticUpdate, A2cLossesWithTheLogProbAndTheProbObjectives) {
  // A = [1 − 0.5, 2 − 0.5] = [0.5, 1.5]; V = 0.2 against R = [1, 2].
  const RolloutBuffer buffer = rollout({0.F, 0.F}, {{0.5F}, {0.5F}}, {{1.F}, {2.F}});
  for (const std::string objective : {"log_prob", "prob"}) {
    SCOPED_TRACE(objective);
    for (int chunks : {1, 2}) {
      SCOPED_TRACE(chunks);
      AcConfig c = config("a2c", false);
      c.update_chunks = chunks;
      c.actor_objective = objective;
      c.ent_coef = 0.01;
      c.vf_coef = 0.5;
      ActorCriticAgent agent(envs::CartPole().spec(), c, torch::kCPU, 1);
      set_biases(agent.network(), {{"policy", kLogits}, {"value", {0.2F}}});
      const AcMetrics m = agent.update(buffer, 0.0);
      const double policy = objective == "log_prob" ? -(0.5 * kLnQuarter + 1.5 * kLnThreeQuarters) / 2  // 0.562335
                                                    : -(0.5 * 0.25 + 1.5 * 0.75) / 2;                   // −0.625
      const double entropy = -(0.25 * kLnQuarter + 0.75 * kLnThreeQuarters);
      const double value = (0.8 * 0.8 + 1.8 * 1.8) / 2;  // 1.94
      EXPECT_NEAR(m.policy_loss, policy, 1e-5) << objective;
      EXPECT_NEAR(m.entropy, entropy, 1e-5);
      EXPECT_NEAR(m.value_loss, value, 1e-5);
      EXPECT_NEAR(m.loss, policy - 0.01 * entropy + 0.5 * value, 1e-5);
      EXPECT_DOUBLE_EQ(m.needs_loss, 0.0);
    }
  }
}

TEST(ActorCriticUpdate, PpoClipsTheRatioAndTheValueAndNormalisesAdvantages) {
  // Acting log-probs make the ratios π/π_old = [1.1, 1.5]: the first inside the clip 0.2, the second outside.
  // A = [0.5, 1.5] normalises to [−1/√2, 1/√2] (std with n − 1). Surrogate: min(1.1·(−0.7071), 1.1·(−0.7071))
  // and min(1.5·0.7071, 1.2·0.7071): policy loss −(−1.1 + 1.2)·0.7071/2 = −0.0353553.
  const RolloutBuffer buffer =
      rollout({static_cast<float>(std::log(0.25 / 1.1)), std::log(0.5F)}, {{0.5F}, {0.5F}}, {{1.F}, {2.F}});
  for (int chunks : {1, 2}) {  // 2: one sample per chunk, the batch statistics still over both
    SCOPED_TRACE(chunks);
    AcConfig c = config("ppo", false);
    c.update_chunks = chunks;
    c.clip_range = 0.2;
    c.clip_range_vf = 0.1;
    c.vf_coef = 1.0;
    ActorCriticAgent agent(envs::CartPole().spec(), c, torch::kCPU, 1);
    set_biases(agent.network(), {{"policy", kLogits}, {"value", {0.8F}}});
    const AcMetrics m = agent.update(buffer, 0.0);
    EXPECT_NEAR(m.policy_loss, -0.1 * std::sqrt(0.5) / 2, 1e-5);
    EXPECT_NEAR(m.clip_fraction, 0.5, 1e-9);
    EXPECT_NEAR(m.approx_kl, ((0.1 - std::log(1.1)) + (0.5 - std::log(1.5))) / 2, 1e-5);  // 0.0496124
    // V = 0.8 moves more than 0.1 from the stored 0.5: clipped to 0.6; the loss takes the larger error per
    // sample: max((0.8 − 1)², (0.6 − 1)²) = 0.16 and max((0.8 − 2)², (0.6 − 2)²) = 1.96.
    EXPECT_NEAR(m.value_loss, (0.16 + 1.96) / 2, 1e-5);
    EXPECT_NEAR(m.loss, m.policy_loss + m.value_loss, 1e-5);
  }
}

TEST(ActorCriticUpdate, IvA2cWeighsTheAdvantagesAndTrainsTheNeeds) {
  // K = 3. Acted with w = [.5, .25, .25]; the needs head now gives [.25, .25, .5]. Stored values 0, so A = r:
  // r = [[1, 0, 2], [0, 2, 0]]. Scalar advantages with the acting weights: [1.0, 0.5]. Needs loss
  // −mean(π(a)·(w_now·A)) = −(0.25·1.25 + 0.75·0.5)/2 = −0.34375. V = [0.1, 0.2, 0.3] against R = r.
  const RolloutBuffer buffer = rollout({0.F, 0.F}, {{0.F, 0.F, 0.F}, {0.F, 0.F, 0.F}},
                                       {{1.F, 0.F, 2.F}, {0.F, 2.F, 0.F}}, {{.5F, .25F, .25F}, {.5F, .25F, .25F}});
  for (int chunks : {1, 2}) {  // 2: one sample per chunk, the batch statistics still over both
    SCOPED_TRACE(chunks);
    AcConfig c = config("a2c", true);
    c.update_chunks = chunks;
    c.vf_coef = 0.5;
    c.needs_coef = 2.0;
    ActorCriticAgent agent(envs::CartPole().spec(), c, torch::kCPU, 1);
    set_biases(agent.network(),
               {{"policy", kLogits}, {"value", {0.1F, 0.2F, 0.3F}}, {"needs", {0.F, 0.F, std::log(2.F)}}});
    const AcMetrics m = agent.update(buffer, 0.0);
    const double policy = -(1.0 * kLnQuarter + 0.5 * kLnThreeQuarters) / 2;  // 0.765068
    const double value = ((0.81 + 0.04 + 2.89) + (0.01 + 3.24 + 0.09)) / 2;  // 3.54
    EXPECT_NEAR(m.policy_loss, policy, 1e-5);
    EXPECT_NEAR(m.needs_loss, -0.34375, 1e-5);
    EXPECT_NEAR(m.value_loss, value, 1e-5);
    EXPECT_NEAR(m.loss, policy + 0.5 * value + 2.0 * -0.34375, 1e-5);
  }
}

TEST(ActorCriticUpdate, IvPpoUsesTheActingWeightsInsideTheClippedSurrogate) {
  // As above with PPO, ratios 1 (acting log-probs = current), no normalisation: the policy loss is
  // −mean(w_acting·A) = −(1.0 + 0.5)/2, the needs loss as for IV-A2C.
  const RolloutBuffer buffer = rollout({static_cast<float>(kLnQuarter), static_cast<float>(kLnThreeQuarters)},
                                       {{0.F, 0.F, 0.F}, {0.F, 0.F, 0.F}}, {{1.F, 0.F, 2.F}, {0.F, 2.F, 0.F}},
                                       {{.5F, .25F, .25F}, {.5F, .25F, .25F}});
  for (int chunks : {1, 2}) {  // 2: one sample per chunk, the batch statistics still over both
    SCOPED_TRACE(chunks);
    AcConfig c = config("ppo", true);
    c.update_chunks = chunks;
    c.normalize_advantage = false;
    ActorCriticAgent agent(envs::CartPole().spec(), c, torch::kCPU, 1);
    set_biases(agent.network(),
               {{"policy", kLogits}, {"value", {0.F, 0.F, 0.F}}, {"needs", {0.F, 0.F, std::log(2.F)}}});
    const AcMetrics m = agent.update(buffer, 0.0);
    EXPECT_NEAR(m.policy_loss, -0.75, 1e-5);
    EXPECT_NEAR(m.needs_loss, -0.34375, 1e-5);
    EXPECT_NEAR(m.clip_fraction, 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace ivrl::agents
