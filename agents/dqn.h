#pragma once
// The DQN family and IV-DQN (shared/reference/ivrl.md). One agent with switches: Double-DQN targets, the
// dueling head, n-step returns, hard or soft (τ) target updates, Huber or MSE loss, gradient-norm clipping
// and ε schedules by steps or by episodes. With `innate`, the network is an IvQNetwork: acting is ε-greedy
// over the needs-behaviour distribution (a random action with random weights softmax(U[0,1)^K), else
// argmax Q with w = W(s)), the stored reward is w·u with the w used, and targets go through the target
// network's W and U.

#include <torch/nn/module.h>
#include <torch/optim/adam.h>
#include <torch/types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agents/acting.h"
#include "agents/dqn_config.h"
#include "agents/gradient_reducer.h"
#include "agents/innate_reward.h"
#include "agents/replay_buffer.h"
#include "core/rng.h"
#include "envs/env_spec.h"
#include "networks/value_network.h"

namespace ivrl::agents {

class Archive;

/// Scalars of one update.
struct DqnMetrics {
  double loss = 0;
  double q_mean = 0;
  double target_mean = 0;
};

class DqnAgent {
 public:
  DqnAgent(const envs::EnvSpec& spec, const DqnConfig& config, torch::Device device, std::uint64_t seed);

  /// ε-greedy actions for obs [N, obs...] and the weights that go with them.
  Acting act(const torch::Tensor& obs, double epsilon);
  /// Greedy Q-values for obs [N, obs...] → [N, A].
  torch::Tensor q_values(const torch::Tensor& obs);
  /// The scalar reward to store for a step: w·u for IV-DQN and fixed weights, else the native reward.
  float reward(float native, const float* utilities, const float* weights) const;
  /// How a step's scalar reward is formed, from config.reward.
  RewardRule reward_rule() const { return reward_rule_; }
  /// One gradient step on `batch`.
  DqnMetrics update(const ReplayBatch& batch);
  /// Hard copy or soft blend of the online weights into the target network.
  void update_target(double tau);
  /// ε for the schedule after `steps` agent steps and `episodes` episodes of a `total_steps` run.
  double epsilon(std::int64_t steps, std::int64_t episodes, std::int64_t total_steps) const;

  const DqnConfig& config() const { return config_; }
  torch::nn::Module& network();
  /// The target network (a copy of network() refreshed by update_target).
  torch::nn::Module& target_network();
  /// Averages every update's gradients through `reducer` (not owned; null: none) before the clip and step.
  void set_gradient_reducer(GradientReducer* reducer) { reducer_ = reducer; }
  /// Saves the online network's parameters to `path` (model.pt, an Archive: agents/state_archive.h).
  void save(const std::string& path);
  /// Loads parameters saved by save(). Throws CheckpointError naming the file.
  void load(const std::string& path);
  /// Writes the whole agent state: network(s), optimizer state and the agent's RNG.
  void save_state(Archive& archive);
  /// Restores what save_state() wrote. Throws CheckpointError (or c10::Error) on a mismatch.
  void load_state(const Archive& archive);

 private:
  DqnConfig config_;
  torch::Device device_;
  int num_actions_;
  int num_utilities_;
  Rng rng_;
  GradientReducer* reducer_ = nullptr;              ///< data-parallel averaging, if any
  RewardRule reward_rule_;                          ///< from config.reward, parsed once
  bool huber_;                                      ///< config.loss == "huber", parsed once
  bool epsilon_by_episodes_;                        ///< config.epsilon_schedule == "episodes", parsed once
  std::unique_ptr<networks::ValueNetwork> online_;  ///< plain, dueling or innate (config)
  std::unique_ptr<networks::ValueNetwork> target_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor fixed_weights_;  ///< [K] on the CPU
};

}  // namespace ivrl::agents
