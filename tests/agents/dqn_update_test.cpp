// One DQN-family update against numbers computed by hand. Every weight of the network is zeroed, so each head
// outputs its bias whatever the observation: Q(s, ·) = b for the plain head, w = softmax(b_needs) and
// U[a, k] = b_utility[a·K + k] for IV-DQN. The target network gets other biases than the online one, so each
// formula's choice of network shows in the numbers. The batch: two transitions, actions [0, 1], n-step returns
// [1, −0.5], discounts [0.9, 0] (the second terminated).

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <string>
#include <vector>

#include "agents/dqn.h"
#include "envs/cartpole.h"

namespace ivrl::agents {
namespace {

DqnConfig config(bool innate, bool double_q, const std::string& loss) {
  DqnConfig c;
  c.innate = innate;
  c.double_q = double_q;
  c.loss = loss;
  c.mlp_hidden = {8};
  c.hidden = 0;
  c.max_grad_norm = 0;
  return c;
}

// Zeroes every parameter of `net`, then sets the bias of `head` (the one of `values.size()` elements).
void set_head_bias(torch::nn::Module& net, const std::string& head, const std::vector<float>& values) {
  torch::NoGradGuard no_grad;
  bool found = false;
  for (auto& p : net.named_parameters()) {
    if (p.key().rfind("encoder", 0) == 0 || p.key().find("weight") != std::string::npos) p.value().zero_();
    if (p.key().rfind(head, 0) == 0 && p.key().find("bias") != std::string::npos &&
        p.value().numel() == static_cast<std::int64_t>(values.size())) {
      p.value().copy_(torch::tensor(values));
      found = true;
    }
  }
  ASSERT_TRUE(found) << head;
}

ReplayBatch two_transitions() {
  ReplayBatch batch;
  batch.obs = torch::randn({2, 4});
  batch.next_obs = torch::randn({2, 4});
  batch.actions = torch::tensor({0, 1}, torch::kInt64);
  batch.returns = torch::tensor({1.F, -0.5F});
  batch.discount = torch::tensor({0.9F, 0.F});
  return batch;
}

// Online Q = [1, 3]; target Q = [2, 0.5].
DqnAgent plain_agent(bool double_q, const std::string& loss) {
  DqnAgent agent(envs::CartPole().spec(), config(false, double_q, loss), torch::kCPU, 1);
  set_head_bias(agent.network(), "q_head", {2.F, 0.5F});
  agent.update_target(1.0);
  set_head_bias(agent.network(), "q_head", {1.F, 3.F});
  return agent;
}

TEST(DqnUpdate, DqnTargetsTakeTheTargetNetworksMaxWithMseAndHuber) {
  // y = [1 + 0.9·max(2, 0.5), −0.5] = [2.8, −0.5]; Q(s, a) = [1, 3]; errors [−1.8, 3.5].
  DqnAgent mse = plain_agent(false, "mse");
  EXPECT_TRUE(torch::allclose(mse.q_values(torch::randn({1, 4})), torch::tensor({{1.F, 3.F}})));
  const DqnMetrics m = mse.update(two_transitions());
  EXPECT_NEAR(m.target_mean, (2.8 - 0.5) / 2, 1e-6);
  EXPECT_NEAR(m.q_mean, 2.0, 1e-6);
  EXPECT_NEAR(m.loss, (1.8 * 1.8 + 3.5 * 3.5) / 2, 1e-5);  // 7.745
  DqnAgent huber = plain_agent(false, "huber");
  EXPECT_NEAR(huber.update(two_transitions()).loss, ((1.8 - 0.5) + (3.5 - 0.5)) / 2, 1e-5);  // |x| − ½ beyond 1
}

TEST(DqnUpdate, DoubleDqnEvaluatesTheOnlineArgmaxWithTheTargetNetwork) {
  // The online net picks action 1 (3 > 1); the target values it at 0.5: y = [1 + 0.9·0.5, −0.5] = [1.45, −0.5].
  DqnAgent agent = plain_agent(true, "mse");
  const DqnMetrics m = agent.update(two_transitions());
  EXPECT_NEAR(m.target_mean, (1.45 - 0.5) / 2, 1e-6);
  EXPECT_NEAR(m.loss, (0.45 * 0.45 + 3.5 * 3.5) / 2, 1e-5);  // 6.22625
}

TEST(DqnUpdate, ASoftUpdateMovesTheTargetTauOfTheWayTowardTheOnlineNetwork) {
  // target ← 0.75·[2, 0.5] + 0.25·[1, 3] = [1.75, 1.125]: y = [1 + 0.9·1.75, −0.5] = [2.575, −0.5].
  DqnAgent agent = plain_agent(false, "mse");
  agent.update_target(0.25);
  EXPECT_NEAR(agent.update(two_transitions()).target_mean, (2.575 - 0.5) / 2, 1e-6);
}

TEST(DqnUpdate, IvDqnTargetsGoThroughTheTargetNetworksNeedsAndUtilities) {
  // K = 3. Online: w = softmax(log[1, 1, 2]) = [.25, .25, .5], U = [[1, 0, 0], [0, 2, 0]] → Q = [0.25, 0.5].
  // Target: w = [.5, .25, .25], U = [[2, 0, 0], [0, 0, 3]] → Q = [1, 0.75], max 1 (with the online w it
  // would be [0.5, 1.5], max 1.5). y = [1 + 0.9·1, −0.5] = [1.9, −0.5]; errors [0.25 − 1.9, 0.5 + 0.5].
  DqnAgent agent(envs::CartPole().spec(), config(true, false, "mse"), torch::kCPU, 1);
  set_head_bias(agent.network(), "needs", {std::log(2.F), 0.F, 0.F});
  set_head_bias(agent.network(), "utility", {2.F, 0.F, 0.F, 0.F, 0.F, 3.F});
  agent.update_target(1.0);
  set_head_bias(agent.network(), "needs", {0.F, 0.F, std::log(2.F)});
  set_head_bias(agent.network(), "utility", {1.F, 0.F, 0.F, 0.F, 2.F, 0.F});
  const torch::Tensor obs = torch::randn({1, 4});
  EXPECT_TRUE(torch::allclose(agent.act(obs, 0.0).weights, torch::tensor({{0.25F, 0.25F, 0.5F}})));
  EXPECT_TRUE(torch::allclose(agent.q_values(obs), torch::tensor({{0.25F, 0.5F}})));
  const DqnMetrics m = agent.update(two_transitions());
  EXPECT_NEAR(m.target_mean, (1.9 - 0.5) / 2, 1e-6);
  EXPECT_NEAR(m.q_mean, 0.375, 1e-6);
  EXPECT_NEAR(m.loss, (1.65 * 1.65 + 1.0 * 1.0) / 2, 1e-5);  // 1.86125
}

}  // namespace
}  // namespace ivrl::agents
