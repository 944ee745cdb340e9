#pragma once
// An exploration bonus by random network distillation (Burda et al., 2018, "Exploration by Random Network
// Distillation"): a fixed, randomly initialised target network maps an observation to features, a predictor
// network learns to reproduce them on the observations the agent visits, and its error on a new observation
// is that observation's novelty: high where the agent has rarely been, falling as it returns. Pixel
// observations are scored on their newest plane, normalised per pixel by running moments and clipped to
// ±5; vectors on the whole vector. The bonus for a rollout step is the novelty of the observation it led
// to, 0 where the episode ended there, divided by the recent root mean square of each env's discounted
// sum of novelties (moments that forget: the bonus keeps its scale as the predictor learns and novelty
// everywhere falls, so it says which frames are new now; a steady novelty earns 1 - gamma per step).

#include <torch/types.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "agents/gradient_reducer.h"
#include "agents/running_moments.h"

namespace ivrl::agents {

class Archive;

struct NoveltyBonusOptions {
  std::vector<std::int64_t> obs_shape;  ///< one observation: [C, H, W] for pixels, [D] for vectors
  bool pixels = false;                  ///< uint8 planes (true) or float vectors
  int num_envs = 1;                     ///< N: one discounted novelty sum per env
  std::int64_t features = 128;          ///< the target's output size
  double lr = 1e-4;                     ///< the predictor's Adam learning rate
  double gamma = 0.99;                  ///< discount of the novelty sums that scale the bonus
  std::uint64_t seed = 0;               ///< initialises both networks
  torch::Device device = torch::kCPU;
};

class NoveltyBonus {
 public:
  explicit NoveltyBonus(NoveltyBonusOptions options);
  ~NoveltyBonus();
  NoveltyBonus(const NoveltyBonus&) = delete;
  NoveltyBonus& operator=(const NoveltyBonus&) = delete;

  /// Each observation's novelty, without learning: obs [B, obs...] → [B] on the CPU (the predictor's mean
  /// squared error over the target's features, on observations normalised by the moments seen so far).
  torch::Tensor novelty(const torch::Tensor& obs);
  /// The bonus [T, N] of a rollout of observations `obs` [T, N, obs...], `last_obs` [N, obs...] (the ones after
  /// its last step) and `done` [T, N] (0/1 where step t ended its episode): step t's is the novelty of the
  /// observation it led to. Merges those observations into the normalising moments, scores them, then takes
  /// one predictor step on them (their mean error) and scales the scores.
  torch::Tensor rollout_bonus(const torch::Tensor& obs, const torch::Tensor& last_obs, const torch::Tensor& done);
  /// The predictor's mean error in the last rollout_bonus() call, before its step (0 before any).
  double last_loss() const { return last_loss_; }
  /// The mean bonus of the last rollout_bonus() call (0 before any).
  double last_bonus() const { return last_bonus_; }

  /// Writes the networks, the optimizer and the running moments.
  void save(Archive& archive);
  /// Restores what save() wrote. Throws CheckpointError on a mismatch.
  void load(const Archive& archive);

  /// Averages the predictor's gradients through `reducer` (not owned; null: none) before each of its steps, so
  /// that a data-parallel world trains one predictor.
  void set_gradient_reducer(GradientReducer* reducer) { reducer_ = reducer; }
  /// The target's and the predictor's parameters: what the ranks of a world must hold alike.
  std::vector<torch::Tensor> parameters() const;

 private:
  struct Networks;
  /// `obs` [B, obs...] as float inputs on the device: a pixel observation's newest plane in [0, 1], or the vector.
  torch::Tensor inputs_of(const torch::Tensor& obs) const;
  /// `inputs` standardised by the running moments and clipped to ±5.
  torch::Tensor normalised(const torch::Tensor& inputs) const;
  /// Per-sample mean squared prediction error [B] of normalised inputs, with the predictor's graph.
  torch::Tensor errors(const torch::Tensor& inputs);

  NoveltyBonusOptions options_;
  std::unique_ptr<Networks> networks_;
  RunningMoments obs_moments_;          ///< per element of a network input, before normalising
  RunningMoments return_moments_;       ///< of the envs' discounted novelty sums
  torch::Tensor novelty_sums_;          ///< [N]: each env's discounted sum so far (never reset: a scale only)
  GradientReducer* reducer_ = nullptr;  ///< data-parallel averaging, if any
  double last_loss_ = 0;
  double last_bonus_ = 0;
};

}  // namespace ivrl::agents
