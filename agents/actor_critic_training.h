#pragma once
// The on-policy training loop of A2C, PPO, IV-A2C and IV-PPO, top to bottom: collect T steps on N envs into
// the rollout buffer (the critic's rewards: the utility vector for the innate variants, the fixed-weight
// sum for the baselines), bootstrap truncated episodes from their final observation, compute GAE(λ)
// returns, update, log. Its state saves and loads after every update (exact resume). Also evaluation.

#include <functional>
#include <string>
#include <vector>

#include "agents/actor_critic.h"
#include "agents/train_config.h"
#include "agents/training_log.h"
#include "agents/training_loop.h"
#include "envs/episode_log.h"
#include "envs/vector_env.h"

namespace ivrl::agents {

/// The metrics an actor-critic progress row carries, in order. torch_fraction is the share of the wall
/// time since the last row spent inside the agent (forward, backward, optimiser), the rest being env
/// stepping and bookkeeping.
const std::vector<std::string>& actor_critic_metric_names();

class ActorCriticLoop : public TrainingLoop {
 public:
  /// A loop training `agent` (which must outlive it) per `config`; runs end at the first rollout boundary
  /// at or past config.steps.
  ActorCriticLoop(const TrainConfig& config, ActorCriticAgent& agent);
  ~ActorCriticLoop() override;

  TrainResult run(const LoopHooks& hooks) override;
  void save(Archive& archive) override;
  void load(const Archive& archive) override;
  void save_model(const std::string& path) override;
  envs::EpisodeLog evaluate(int episodes, std::uint64_t seed) override;
  const std::vector<std::string>& metric_names() const override;
  std::int64_t steps() const override { return steps_; }
  torch::nn::Module& network() override;

 private:
  void collect_step(int t);
  void emit_row(const LoopHooks& hooks, bool scheduled);
  /// Runs `body`, counting its time as time inside the agent.
  template <class Body>
  void in_agent(Body&& body);

  TrainConfig config_;
  ActorCriticAgent& agent_;
  envs::VectorEnv env_;
  RolloutBuffer rollout_;
  std::vector<std::uint8_t> batch_;
  torch::Tensor obs_;
  torch::Tensor rewards_, terminated_, truncated_, final_values_, actions_;
  std::vector<torch::Tensor> final_obs_;
  std::vector<int> truncated_envs_;
  std::vector<double> innate_return_;
  TrainingLog log_;
  AcMetrics last_;
  bool started_ = false;
  std::int64_t steps_ = 0;
  std::int64_t episodes_ = 0;
  std::int64_t next_log_;
  std::int64_t logged_steps_ = 0;
  double torch_seconds_ = 0;
  double window_start_ = 0;
};

/// Trains `agent` per `config` from scratch, calling `log` every log_interval steps.
TrainResult train_actor_critic(const TrainConfig& config, ActorCriticAgent& agent,
                               const std::function<void(const ProgressRow&)>& log);

/// Plays `episodes` episodes with the agent's most probable actions (greedy) or sampled ones.
envs::EpisodeLog evaluate(ActorCriticAgent& agent, const envs::EnvConfig& env_config, int episodes, bool greedy,
                          std::uint64_t seed);

}  // namespace ivrl::agents
