#pragma once
// The DQN-family training loop (paper Alg. 1 for IV-DQN), top to bottom: act ε-greedily on N envs, store
// each transition with its innate (or baseline) reward, update every train_freq steps once learning has
// started, refresh the target network, log. Also greedy evaluation.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "agents/dqn.h"
#include "envs/episode_log.h"
#include "envs/registry.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

/// The algorithms ivrl-train knows (DESIGN.md).
const std::vector<std::string>& algorithm_names();
/// True for dqn, double-dqn, dueling-dqn, iv-dqn.
bool is_dqn_family(const std::string& algo);

struct TrainConfig {
  std::string algo = "dqn";          ///< dqn, double-dqn, dueling-dqn, iv-dqn (the others: later issues)
  envs::EnvConfig env;               ///< the environment
  std::int64_t steps = 50000;        ///< total agent steps (one action of one env)
  std::uint64_t seed = 0;            ///< run seed
  int num_envs = 1;                  ///< envs stepped together
  int env_threads = 1;               ///< threads stepping them
  int torch_threads = 1;             ///< torch intra-op threads
  std::string device = "auto";       ///< cpu, cuda or auto
  std::int64_t log_interval = 1000;  ///< agent steps between progress rows
  int eval_episodes = 20;            ///< greedy episodes at the end
  DqnConfig dqn;                     ///< the DQN-family settings

  void describe(ConfigSchema& schema);
  /// Sets the switches `algo` implies (double_q, dueling, innate). Throws ConfigError for an unknown algo.
  void apply_algorithm();
};

/// One progress.csv row.
struct ProgressRow {
  std::int64_t env_steps = 0;
  std::int64_t frames = 0;
  std::int64_t episodes = 0;
  double score_mean = 0;          ///< native score, last 100 episodes
  double innate_return_mean = 0;  ///< summed stored reward per episode, last 100 episodes
  double episode_tics_mean = 0;
  double agent_steps_per_s = 0;
  double epsilon = 0;
  double loss = 0;
  double q_mean = 0;
  std::vector<double> needs;  ///< mean needs weights used since the last row, per utility
};

struct TrainResult {
  std::int64_t steps = 0;
  std::int64_t episodes = 0;
  double seconds = 0;
};

/// Trains `agent` per `config`, calling `log` every log_interval steps.
TrainResult train_dqn(const TrainConfig& config, DqnAgent& agent, const std::function<void(const ProgressRow&)>& log);

/// Agent steps evaluation allows per requested episode before it stops with the episodes finished so far.
inline constexpr std::int64_t kMaxEvalStepsPerEpisode = 20000;

/// Plays `episodes` episodes of `env_config` with ε-greedy actions of `agent` (ε = 0: greedy), stopping
/// early (with fewer episodes) after episodes × kMaxEvalStepsPerEpisode steps.
envs::EpisodeLog evaluate(DqnAgent& agent, const envs::EnvConfig& env_config, int episodes, double epsilon,
                          std::uint64_t seed);

}  // namespace ivrl::agents
