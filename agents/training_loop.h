#pragma once
// A training run as an object that can stop at a safe point, write its whole state and be rebuilt from it:
// what checkpoints, exact resume and graceful stops are built on. Both algorithm families implement it.

#include <torch/nn/module.h>
#include <torch/types.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/train_config.h"
#include "agents/training_log.h"
#include "core/error.h"
#include "envs/episode_log.h"

namespace ivrl::envs {
struct EnvSpec;
}

namespace ivrl::agents {

class Archive;

/// What a running loop calls back.
struct LoopHooks {
  std::function<void(const ProgressRow&)> log;  ///< every log_interval agent steps and at the end
  /// At every point where the state may be saved (after each agent step for the DQN family, after each
  /// update for the actor-critics), with the steps done; returning false stops the run there.
  std::function<bool(std::int64_t steps)> at_boundary;
};

/// A loss or parameter became NaN or infinite: the run cannot go on. Exit code 1.
class NonFiniteError : public Error {
 public:
  NonFiniteError(std::int64_t step, const std::string& what);
  std::int64_t step() const { return step_; }

 private:
  std::int64_t step_;
};

class TrainingLoop {
 public:
  virtual ~TrainingLoop() = default;
  /// Trains from the current state until config.steps (or a hook stops it). Throws NonFiniteError.
  virtual TrainResult run(const LoopHooks& hooks) = 0;
  /// Writes the loop's whole state: agent, optimizer, RNGs, counters, env episodes, replay buffer.
  virtual void save(Archive& archive) = 0;
  /// Restores what save() wrote into a loop built from the same config. Throws CheckpointError.
  virtual void load(const Archive& archive) = 0;
  /// Writes the network's parameters alone (model.pt).
  virtual void save_model(const std::string& path) = 0;
  /// Plays `episodes` greedy episodes on a separate env seeded from `seed`.
  virtual envs::EpisodeLog evaluate(int episodes, std::uint64_t seed) = 0;
  /// The names of the metrics in ProgressRow::metrics.
  virtual const std::vector<std::string>& metric_names() const = 0;
  virtual std::int64_t steps() const = 0;
  /// The network being trained (for checks such as finite parameters).
  virtual torch::nn::Module& network() = 0;
};

/// The loop for config.algo (either family) on an env with `spec`, its agent seeded from config.seed.
std::unique_ptr<TrainingLoop> make_training_loop(const TrainConfig& config, const envs::EnvSpec& spec,
                                                 torch::Device device);

/// Throws NonFiniteError naming `step` and `name` unless `value` is finite.
void check_finite(double value, const char* name, std::int64_t step);
/// Throws NonFiniteError naming the first parameter of `module` holding a NaN or an infinity.
void check_finite_parameters(torch::nn::Module& module, std::int64_t step);

}  // namespace ivrl::agents
