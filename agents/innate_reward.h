#pragma once
// The innate-value reward R = w · u of the IVRL model (shared/reference/ivrl.md).

#include <torch/types.h>

namespace ivrl::agents {

/// Per-sample innate reward: weights [B, K] · utilities [B, K] → [B].
torch::Tensor innate_reward(const torch::Tensor& weights, const torch::Tensor& utilities);

/// Fixed baseline weights: [K] filled with `value` (the paper's baselines use 0.25 each).
torch::Tensor fixed_weights(int num_utilities, double value, torch::Device device = torch::kCPU);

}  // namespace ivrl::agents
