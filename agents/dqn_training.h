#pragma once
// The DQN-family training loop (paper Alg. 1 for IV-DQN), top to bottom: act ε-greedily on N envs, store
// each transition with its innate (or baseline) reward, update every train_freq steps once learning has
// started, refresh the target network, log. Its whole state (agent, replay buffer, RNGs, counters, env
// episodes) saves and loads for exact resume. Also greedy evaluation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "agents/dqn.h"
#include "agents/train_config.h"
#include "agents/training_log.h"
#include "agents/training_loop.h"
#include "envs/episode_log.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

/// The metrics a DQN-family progress row carries, in order.
const std::vector<std::string>& dqn_metric_names();

class DqnLoop : public TrainingLoop {
 public:
  /// A loop training `agent` (which must outlive it) per `config`.
  DqnLoop(const TrainConfig& config, DqnAgent& agent);
  ~DqnLoop() override;

  TrainResult run(const LoopHooks& hooks) override;
  void save(Archive& archive) override;
  void load(const Archive& archive) override;
  void save_model(const std::string& path) override;
  envs::EpisodeLog evaluate(int episodes, std::uint64_t seed) override;
  const std::vector<std::string>& metric_names() const override;
  std::int64_t steps() const override { return steps_; }
  /// Gradient updates done so far.
  std::int64_t updates() const { return updates_; }
  torch::nn::Module& network() override;

 private:
  void start();
  void step_envs(double epsilon);
  void learn();

  TrainConfig config_;
  DqnAgent& agent_;
  envs::VectorEnv env_;
  ReplayBuffer buffer_;
  Rng sample_rng_;
  std::vector<std::uint8_t> batch_;
  torch::Tensor obs_;
  std::vector<double> innate_return_;
  TrainingLog log_;
  DqnMetrics last_;
  bool started_ = false;
  std::int64_t steps_ = 0;
  std::int64_t episodes_ = 0;
  std::int64_t next_log_;
  std::int64_t next_target_;
  std::int64_t next_train_;
  bool soft_target_;  ///< config.dqn.target_update == "soft", parsed once
  std::int64_t updates_ = 0;
};

/// Trains `agent` per `config` from scratch, calling `log` every log_interval steps.
TrainResult train_dqn(const TrainConfig& config, DqnAgent& agent, const std::function<void(const ProgressRow&)>& log);

/// Plays `episodes` episodes of `env_config` with ε-greedy actions of `agent` (ε = 0: greedy); see
/// evaluate_policy.
envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed);

}  // namespace ivrl::agents
