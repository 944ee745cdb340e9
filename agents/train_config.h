#pragma once
// What one training run is: the algorithm, the environment, the budget, the seed, the resources and every
// algorithm family's settings (the resolved config.yaml). Torch-free.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agents/actor_critic_config.h"
#include "agents/dqn_config.h"
#include "envs/registry.h"

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

/// The algorithms ivrl-train knows (DESIGN.md).
const std::vector<std::string>& algorithm_names();
/// True for dqn, double-dqn, dueling-dqn, iv-dqn; the others (a2c, ppo, iv-a2c, iv-ppo) are actor-critics.
bool is_dqn_family(const std::string& algo);
/// The family whose settings `algo` shares: "dqn" (the DQN family), "a2c" (a2c, iv-a2c) or "ppo" (ppo, iv-ppo).
std::string algorithm_family(const std::string& algo);

struct TrainConfig {
  std::string algo = "dqn";                  ///< one of algorithm_names()
  envs::EnvConfig env;                       ///< the environment
  std::int64_t steps = 50000;                ///< total agent steps (one action of one env)
  std::uint64_t seed = 0;                    ///< run seed
  int num_envs = 1;                          ///< envs stepped together
  int env_threads = 1;                       ///< threads stepping them
  int torch_threads = 1;                     ///< torch intra-op threads
  std::string device = "auto";               ///< cpu, cuda or auto
  std::int64_t log_interval = 1000;          ///< agent steps between progress rows
  int eval_episodes = 20;                    ///< greedy episodes at the end
  std::int64_t checkpoint_interval = 50000;  ///< agent steps between writes of checkpoints/latest
  bool checkpoint_replay = true;             ///< DQN family: checkpoints hold the replay buffer (exact resume)
  std::int64_t eval_interval = 100000;       ///< agent steps between evaluations for checkpoints/best (0: none)
  int eval_periodic_episodes = 10;           ///< greedy episodes per periodic evaluation
  DqnConfig dqn;                             ///< the DQN-family settings
  AcConfig ac;                               ///< the actor-critic settings

  void describe(ConfigSchema& schema);
  /// Sets the switches `algo` implies (dqn: double_q, dueling, innate; ac: method, innate).
  void apply_algorithm();
};

/// Throws ConfigError naming the first key the user set in `schema` (its assigned fields) that this run
/// would ignore: dqn.* for an actor-critic, ac.* for the DQN family, env.game.* and env.frames.* on
/// CartPole, env.cartpole.* on a scenario, and settings their own section ignores here (PPO's on A2C, the soft
/// target's with hard copies, one epsilon schedule's with the other, ac.novelty_lr without the bonus, a pixel
/// encoder's on a vector env, the vector encoder's on a scenario, annealing a zero ac.ent_coef). A setting that
/// silently does nothing is a mistake. Then checks the
/// update sizes (agents/update_sizes.h).
void check_settings_apply(const TrainConfig& config, const ConfigSchema& schema);

/// The first setting in which two configs differ, as their plain YAML lines ("" past the end of one).
struct ConfigDifference {
  std::string stored;
  std::string now;
};

/// Compares two TrainConfig YAML texts by value (doc comments ignored), leaving out the top-level keys in
/// `ignored` (e.g. steps, which a resume may raise). Each text is loaded strictly; errors name `stored_source`
/// or `now_source`. Nothing when they agree.
std::optional<ConfigDifference> config_difference(const std::string& stored, const std::string& stored_source,
                                                  const std::string& now, const std::string& now_source,
                                                  const std::vector<std::string>& ignored);

struct TrainResult {
  std::int64_t steps = 0;
  std::int64_t episodes = 0;
  double seconds = 0;
};

}  // namespace ivrl::agents
