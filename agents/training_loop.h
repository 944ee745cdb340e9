#pragma once
// The one training loop of every algorithm (agents/algorithm.h), top to bottom:
//   act on the N envs' observations → step the envs → the innate return and episode statistics for the
//   log → the algorithm observes the step → update when it is due → a progress row every log_interval
//   agent steps → at each safe point, the hook that checkpoints, evaluates or stops.
// A run stopped at a safe point writes its whole state (loop counters, env episodes, the algorithm's own
// state) and a loop built from the same config resumes from it bit for bit.

#include <torch/types.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/algorithm.h"
#include "agents/train_config.h"
#include "agents/training_log.h"
#include "core/error.h"
#include "envs/episode_log.h"
#include "envs/vector_env.h"

namespace torch::nn {
class Module;
}

namespace ivrl::agents {

class Archive;

/// What a running loop calls back.
struct LoopHooks {
  std::function<void(const ProgressRow&)> log;  ///< every log_interval agent steps and at a session's end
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

/// Where a loop's wall time went since it was built, in seconds.
struct LoopTimes {
  double env = 0;      ///< stepping the envs (VectorEnv::step)
  double act = 0;      ///< Algorithm::act: the acting forward pass (and the rollout's record of it)
  double observe = 0;  ///< Algorithm::observe: the replay or rollout buffer (and bootstrap values)
  double update = 0;   ///< Algorithm::update: the gradient steps
  double total = 0;    ///< inside run(), the above and the rest (innate returns, logging, hooks) together

  /// The time inside the algorithm: acting, buffer and updates.
  double algorithm() const { return act + observe + update; }
};

class TrainingLoop {
 public:
  /// A loop training `algorithm` (built for config.num_envs envs) on config.env.
  TrainingLoop(const TrainConfig& config, std::unique_ptr<Algorithm> algorithm);
  ~TrainingLoop();

  /// Trains from the current state until config.steps, ending at a safe point (or where a hook stops it).
  /// Throws NonFiniteError.
  TrainResult run(const LoopHooks& hooks);
  /// Writes the whole state: counters, env episodes, log windows and the algorithm's state.
  void save(Archive& archive);
  /// Restores what save() wrote into a loop built from the same config. Throws CheckpointError.
  void load(const Archive& archive);
  /// Writes the network's parameters alone (model.pt).
  void save_model(const std::string& path) { algorithm_->save_model(path); }
  /// Plays `episodes` greedy episodes on a separate env seeded from `seed`.
  envs::EpisodeLog evaluate(int episodes, std::uint64_t seed);
  /// The names of the metrics in ProgressRow::metrics: the algorithm's, then torch_fraction (the share of
  /// the wall time since the last row spent inside the algorithm, the rest being env stepping and
  /// bookkeeping).
  const std::vector<std::string>& metric_names() const { return metric_names_; }
  std::int64_t steps() const { return steps_; }
  /// Where the time went so far (a run in progress included).
  LoopTimes times() const;
  /// The algorithm's updates so far (Algorithm::updates).
  std::int64_t updates() const { return algorithm_->updates(); }
  /// The network being trained (for checks such as finite parameters).
  torch::nn::Module& network() { return algorithm_->network(); }
  /// Has every update average its gradients through `reducer` (Algorithm::set_gradient_reducer).
  void set_gradient_reducer(GradientReducer* reducer) { algorithm_->set_gradient_reducer(reducer); }
  /// What data-parallel ranks must hold alike (Algorithm::replicated_tensors).
  std::vector<torch::Tensor> replicated_tensors() { return algorithm_->replicated_tensors(); }

 private:
  void start();
  void step_envs();
  void emit_row(const LoopHooks& hooks, bool scheduled);
  RunClock clock() const { return RunClock{steps_, episodes_, config_.steps}; }
  /// Runs `body`, adding its time to `phase`; returns what `body` returns.
  template <class Body>
  decltype(auto) timed(double LoopTimes::*phase, Body&& body);

  TrainConfig config_;
  envs::VectorEnv env_;
  std::unique_ptr<Algorithm> algorithm_;
  std::vector<std::string> metric_names_;
  std::vector<std::uint8_t> batch_;
  torch::Tensor obs_;
  StepBatch step_;
  std::vector<double> innate_return_;
  TrainingLog log_;
  bool started_ = false;
  std::int64_t steps_ = 0;
  std::int64_t episodes_ = 0;
  std::int64_t next_log_;
  std::int64_t logged_steps_ = 0;
  LoopTimes times_;
  double run_start_ = -1;        ///< steady time run() began, while it runs
  double window_algorithm_ = 0;  ///< times_.algorithm() when the current progress row's window began
  double window_start_ = 0;
};

/// The loop for config.algo on an env with `spec`, its algorithm seeded from config.seed.
std::unique_ptr<TrainingLoop> make_training_loop(const TrainConfig& config, const envs::EnvSpec& spec,
                                                 torch::Device device);

/// Throws NonFiniteError naming `step` and `name` unless `value` is finite.
void check_finite(double value, const char* name, std::int64_t step);
/// Throws NonFiniteError naming the first parameter of `module` holding a NaN or an infinity.
void check_finite_parameters(torch::nn::Module& module, std::int64_t step);

}  // namespace ivrl::agents
