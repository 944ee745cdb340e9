#include "agents/update_sizes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "agents/train_config.h"
#include "core/config.h"
#include "core/error.h"

namespace ivrl::agents {
namespace {

// Where the first of `keys` the user set was set, else "the preset".
std::string source_of(const ConfigSchema& schema, std::initializer_list<const char*> keys) {
  const std::vector<AssignedField> fields = assigned_fields(schema);
  for (const char* key : keys) {
    for (const AssignedField& field : fields) {
      if (field.key == key) return field.source;
    }
  }
  return "the preset";
}

void check_replay_sizes(const TrainConfig& config, const ConfigSchema& schema) {
  const DqnConfig& dqn = config.dqn;
  const std::int64_t envs = config.num_envs;
  const std::int64_t stack = config.env.frames.enabled ? config.env.frames.stack : 1;
  const std::int64_t ring = std::max<std::int64_t>(dqn.buffer_size, 4 * envs) / envs;  // as the replay buffer
  const std::int64_t window = dqn.n_step + stack;
  if (ring < window) {
    throw ConfigError(fmt::format(
        "{}: dqn.buffer_size is {}, so each of the {} envs keeps {} transitions, fewer than one {}-step sample "
        "with its {}-frame stack needs ({}); set dqn.buffer_size to at least {} (or a smaller dqn.n_step)",
        source_of(schema, {"dqn.buffer_size", "dqn.n_step", "num_envs", "env.frames.stack"}), dqn.buffer_size, envs,
        ring, dqn.n_step, stack, window, window * envs));
  }
  const std::int64_t capacity = ring * envs;
  if (dqn.batch_size > capacity) {
    throw ConfigError(fmt::format(
        "{}: dqn.batch_size is {} but the replay buffer holds {}; a batch would draw the same transitions many "
        "times, so set dqn.batch_size to at most {} (or raise dqn.buffer_size)",
        source_of(schema, {"dqn.batch_size", "dqn.buffer_size"}), dqn.batch_size, capacity, capacity));
  }
  // The first update follows the first vector step at or past learning_starts (at least one): each env has
  // then stepped that many times, and needs n_step steps for one whole n-step window.
  const std::int64_t vector_steps =  // ceil(learning_starts / envs), without overflowing near INT64_MAX
      std::max<std::int64_t>(1, dqn.learning_starts / envs + (dqn.learning_starts % envs != 0 ? 1 : 0));
  if (vector_steps < dqn.n_step) {
    const std::int64_t least = (static_cast<std::int64_t>(dqn.n_step) - 1) * envs + 1;
    throw ConfigError(fmt::format(
        "{}: dqn.learning_starts is {}, but the first update would come after {} steps of each env, before any "
        "{}-step return exists (dqn.n_step, num_envs {}); set dqn.learning_starts to at least {}",
        source_of(schema, {"dqn.learning_starts", "dqn.n_step", "num_envs"}), dqn.learning_starts, vector_steps,
        dqn.n_step, envs, least));
  }
}

void check_rollout_sizes(const TrainConfig& config, const ConfigSchema& schema) {
  const AcConfig& ac = config.ac;
  const bool recurrent = ac.gru > 0;
  const bool ppo = ac.method == "ppo";
  if (recurrent && ac.trunk != "shared") {
    throw ConfigError(
        fmt::format("{}: ac.gru is {} but ac.trunk is {}; a recurrent policy needs one shared trunk, "
                    "so set ac.trunk=shared (or ac.gru=0)",
                    source_of(schema, {"ac.gru", "ac.trunk"}), ac.gru, ac.trunk));
  }
  // What a gradient step splits: samples, or whole env sequences for a recurrent policy.
  const std::int64_t units = recurrent ? config.num_envs : static_cast<std::int64_t>(ac.n_steps) * config.num_envs;
  const char* unit = recurrent ? "env sequences" : "samples";
  if (ppo && ac.minibatches > units) {
    const std::string source = source_of(schema, {"ac.minibatches", "ac.gru", "ac.n_steps", "num_envs"});
    throw ConfigError(
        recurrent ? fmt::format("{}: ac.minibatches is {} but num_envs is {}; a recurrent PPO minibatch holds whole "
                                "env sequences, so set ac.minibatches to at most {} (or more envs)",
                                source, ac.minibatches, units, units)
                  : fmt::format("{}: ac.minibatches is {} but a rollout holds only {} samples (ac.n_steps x "
                                "num_envs); set ac.minibatches to at most {} (or a longer rollout)",
                                source, ac.minibatches, units, units));
  }
  // The largest a minibatch gets (they differ by at most one when the rollout does not divide evenly).
  const std::int64_t per_step = ppo ? (units + ac.minibatches - 1) / ac.minibatches : units;
  if (ac.update_chunks > per_step) {
    throw ConfigError(fmt::format(
        "{}: ac.update_chunks is {} but a gradient step has only {} {} to split; set ac.update_chunks to at most {}",
        source_of(schema, {"ac.update_chunks", "ac.minibatches", "ac.n_steps", "num_envs"}), ac.update_chunks, per_step,
        unit, per_step));
  }
}

}  // namespace

void check_update_sizes(const TrainConfig& config, const ConfigSchema& schema) {
  if (config.env_threads > config.num_envs) {
    throw ConfigError(fmt::format("{}: env_threads is {} but num_envs is {}; use at most one thread per env",
                                  source_of(schema, {"env_threads", "num_envs"}), config.env_threads, config.num_envs));
  }
  if (is_dqn_family(config.algo)) {
    check_replay_sizes(config, schema);
  } else {
    check_rollout_sizes(config, schema);
  }
}

}  // namespace ivrl::agents
