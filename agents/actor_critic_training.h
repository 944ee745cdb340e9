#pragma once
// The on-policy training loop of A2C, PPO, IV-A2C and IV-PPO, top to bottom: collect T steps on N envs into
// the rollout buffer (the critic's rewards: the utility vector for the innate variants, the fixed-weight
// sum for the baselines), bootstrap truncated episodes from their final observation, compute GAE(λ)
// returns, update, log. Also greedy evaluation.

#include <functional>
#include <string>
#include <vector>

#include "agents/actor_critic.h"
#include "agents/train_config.h"
#include "agents/training_log.h"
#include "envs/episode_log.h"

namespace ivrl::agents {

/// The metrics an actor-critic progress row carries, in order. torch_fraction is the share of the wall
/// time since the last row spent inside the agent (forward, backward, optimiser), the rest being env
/// stepping and bookkeeping.
const std::vector<std::string>& actor_critic_metric_names();

/// Trains `agent` per `config` (whole rollouts: the run ends at the first rollout boundary at or past
/// config.steps), calling `log` every log_interval steps.
TrainResult train_actor_critic(const TrainConfig& config, ActorCriticAgent& agent,
                               const std::function<void(const ProgressRow&)>& log);

/// Plays `episodes` episodes with the agent's most probable actions (greedy) or sampled ones.
envs::EpisodeLog evaluate(ActorCriticAgent& agent, const envs::EnvConfig& env_config, int episodes, bool greedy,
                          std::uint64_t seed);

}  // namespace ivrl::agents
