#pragma once
// The on-policy rollout buffer: T steps × N envs, preallocated from the spec, with GAE(λ) returns and
// advantages for vector rewards (K utilities at once; K = 1 is the scalar case). λ = 1 gives the n-step
// returns of A2C bootstrapped from the value after the last step. Termination stops bootstrapping;
// truncation bootstraps from the value of the episode's final observation.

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
  const RolloutBufferOptions& options() const { return options_; }

 private:
  RolloutBufferOptions options_;
  torch::Tensor obs_, actions_, log_probs_, values_, rewards_, terminated_, truncated_, final_values_;
  torch::Tensor advantages_, returns_, weights_;
};

}  // namespace ivrl::agents
