#pragma once
// The sizes a run's updates draw from, checked against what the run collects before anything starts: a
// replay window or a minibatch that cannot be filled is a config error naming the keys, not a crash or a
// silent clamp in the middle of a run.

namespace ivrl {
class ConfigSchema;
}

namespace ivrl::agents {

struct TrainConfig;

/// Throws ConfigError, naming where the first key involved was set (else "the preset"), when env_threads
/// exceeds num_envs; for the DQN family, when each env's replay ring (buffer_size / num_envs) holds fewer
/// transitions than one n-step sample needs (n_step + the frame stack), batch_size exceeds the buffer, or the
/// first update (after the vector step at or past learning_starts) comes before every env has one n-step
/// window; for the
/// actor-critics, when a recurrent policy (ac.gru) is not on one shared trunk, a PPO pass has more
/// minibatches than a rollout has samples (recurrent: envs), or update_chunks exceeds what one gradient step
/// splits (samples, or env sequences for a recurrent policy).
void check_update_sizes(const TrainConfig& config, const ConfigSchema& schema);

}  // namespace ivrl::agents
