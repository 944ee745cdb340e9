#pragma once
// The DQN-family training loop (paper Alg. 1 for IV-DQN), top to bottom: act ε-greedily on N envs, store
// each transition with its innate (or baseline) reward, update every train_freq steps once learning has
// started, refresh the target network, log. Also greedy evaluation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "agents/dqn.h"
#include "agents/train_config.h"
#include "agents/training_log.h"
#include "envs/episode_log.h"

namespace ivrl::agents {

/// Trains `agent` per `config`, calling `log` every log_interval steps.
TrainResult train_dqn(const TrainConfig& config, DqnAgent& agent, const std::function<void(const ProgressRow&)>& log);

/// The metrics a DQN-family progress row carries, in order.
const std::vector<std::string>& dqn_metric_names();

/// Plays `episodes` episodes of `env_config` with ε-greedy actions of `agent` (ε = 0: greedy); see
/// evaluate_policy.
envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed);

}  // namespace ivrl::agents
