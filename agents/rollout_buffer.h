#pragma once
// The on-policy rollout buffer: T steps × N envs, preallocated from the spec, with GAE(λ) returns and
// advantages for vector rewards (K utilities at once; K = 1 is the scalar case). λ = 1 gives the n-step
// returns of A2C bootstrapped from the value after the last step. Termination stops bootstrapping;
// truncation bootstraps from the value of the episode's final observation. For a recurrent policy it also
// keeps the envs' states at the rollout's start, from which the update replays each env's sequence.

#include <torch/types.h>

#include <cstdint>
#include <vector>

namespace ivrl::agents {

struct RolloutBufferOptions {
  int steps = 5;                        ///< T
  int num_envs = 1;                     ///< N
  std::vector<std::int64_t> obs_shape;  ///< one observation
  bool pixels = false;                  ///< uint8 (true) or float observations
  int num_utilities = 1;                ///< K: value outputs per step
  int num_weights = 0;                  ///< needs weights stored per step (the IV variants: K), 0 for none
  std::int64_t state_size = 0;          ///< a recurrent policy's state size H (0: not recurrent)
};

class RolloutBuffer {
 public:
  explicit RolloutBuffer(RolloutBufferOptions options);

  /// Stores step t's decision: obs [N, obs...], actions [N], log_probs [N], values [N, K] (V(s_t)) and, where
  /// the options store them, the needs weights acted with [N, num_weights].
  void record_action(int t, const torch::Tensor& obs, const torch::Tensor& actions, const torch::Tensor& log_probs,
                     const torch::Tensor& values, const torch::Tensor& weights = {});
  /// Stores step t's outcome: rewards [N, K], terminated/truncated [N] (0/1), final_values [N, K]: V of the
  /// final observation where truncated.
  void record_outcome(int t, const torch::Tensor& rewards, const torch::Tensor& terminated,
                      const torch::Tensor& truncated, const torch::Tensor& final_values);
  /// record_action and record_outcome at once.
  void add(int t, const torch::Tensor& obs, const torch::Tensor& actions, const torch::Tensor& log_probs,
           const torch::Tensor& values, const torch::Tensor& rewards, const torch::Tensor& terminated,
           const torch::Tensor& truncated, const torch::Tensor& final_values, const torch::Tensor& weights = {});
  /// Stores the recurrent states [N, H] the envs start step 0 from (the options' state_size > 0).
  void record_state(const torch::Tensor& state);
  /// Adds `bonus` [T, N] to every one of the K rewards of each step (before compute(); for the innate
  /// variants w·(u + b·1) = w·u + b, since the needs weights sum to 1).
  void add_bonus(const torch::Tensor& bonus);
  /// [T, N]: 1 where step t ended its episode (terminated or truncated).
  torch::Tensor dones() const;
  /// Fills advantages() and returns() from `last_values` [N, K] = V(s_T).
  void compute(const torch::Tensor& last_values, double gamma, double lambda);

  const torch::Tensor& obs() const { return obs_; }                // [T, N, obs...]
  const torch::Tensor& actions() const { return actions_; }        // [T, N] int64
  const torch::Tensor& log_probs() const { return log_probs_; }    // [T, N]
  const torch::Tensor& values() const { return values_; }          // [T, N, K]
  const torch::Tensor& rewards() const { return rewards_; }        // [T, N, K]
  const torch::Tensor& weights() const { return weights_; }        // [T, N, num_weights] (undefined if 0)
  const torch::Tensor& advantages() const { return advantages_; }  // [T, N, K]
  const torch::Tensor& returns() const { return returns_; }        // [T, N, K]: advantages + values
  const torch::Tensor& initial_state() const { return state_; }    // [N, H] (undefined if not recurrent)
  /// [T, N]: 1 where step t's observation starts a new episode (the one after a done); 0 at t = 0, whose
  /// episode ends are already in initial_state().
  torch::Tensor episode_starts() const;
  const RolloutBufferOptions& options() const { return options_; }

 private:
  RolloutBufferOptions options_;
  torch::Tensor obs_, actions_, log_probs_, values_, rewards_, terminated_, truncated_, final_values_;
  torch::Tensor advantages_, returns_, weights_, state_;
};

}  // namespace ivrl::agents
