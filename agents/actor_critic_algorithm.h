#pragma once
// A2C, PPO, IV-A2C and IV-PPO behind the Algorithm interface: T steps of N envs collected into the rollout
// buffer (the critic's rewards: the utility vector for the innate variants, the fixed-weight sum for the
// baselines), truncated episodes bootstrapped from their final observation, an optional novelty bonus
// added to every step's rewards (agents/novelty_bonus.h), GAE(λ) returns, one update per full rollout. Its
// state saves between rollouts.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agents/actor_critic.h"
#include "agents/algorithm.h"
#include "agents/novelty_bonus.h"
#include "agents/rollout_buffer.h"

namespace ivrl::agents {

struct TrainConfig;

/// The metrics an actor-critic progress row carries, in order (with the novelty bonus on, two more follow:
/// novelty_loss and bonus).
const std::vector<std::string>& actor_critic_metric_names();

class ActorCriticAlgorithm : public Algorithm {
 public:
  ActorCriticAlgorithm(const TrainConfig& config, const envs::EnvSpec& spec, int num_envs, torch::Device device);

  void begin(const torch::Tensor& /*obs*/) override {}
  const Acting& act(const torch::Tensor& obs, const RunClock& clock) override;
  void observe(const StepBatch& step) override;
  bool ready(std::int64_t /*steps*/) const override { return t_ == config_.n_steps; }
  void update(const torch::Tensor& obs, const RunClock& clock) override;
  bool at_safe_point() const override { return t_ == 0; }

  const std::vector<std::string>& metric_names() const override { return metric_names_; }
  std::vector<double> metrics() const override;
  std::int64_t updates() const override { return updates_; }
  RewardRule reward_rule() const override { return agent_.reward_rule(); }

  std::vector<int> greedy(const torch::Tensor& obs, const std::vector<std::uint8_t>& starts) override;
  torch::nn::Module& network() override { return agent_.network(); }
  void set_gradient_reducer(GradientReducer* reducer) override;
  /// The network's parameters and buffers, and the novelty bonus's networks when it is on.
  std::vector<torch::Tensor> replicated_tensors() override;
  void save_model(const std::string& path) override { agent_.save(path); }
  void save(Archive& archive) override;
  void load(const Archive& archive, const torch::Tensor& obs, std::int64_t steps) override;

 private:
  AcConfig config_;
  ActorCriticAgent agent_;
  RolloutBuffer rollout_;
  int t_ = 0;                 ///< steps collected into the rollout
  Acting acting_;             ///< the last act()'s actions and weights
  torch::Tensor state_;       ///< [N, gru]: each env's recurrent state (undefined when not recurrent)
  torch::Tensor eval_state_;  ///< greedy()'s own states, apart from training's
  torch::Tensor rewards_, terminated_, truncated_, final_values_, actions_;
  std::vector<torch::Tensor> final_obs_;
  std::vector<int> truncated_envs_;
  std::unique_ptr<NoveltyBonus> novelty_;  ///< the exploration bonus (null when ac.novelty is 0)
  std::vector<std::string> metric_names_;
  AcMetrics last_;
  std::int64_t updates_ = 0;
};

}  // namespace ivrl::agents
