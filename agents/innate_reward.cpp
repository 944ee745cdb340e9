#include "agents/innate_reward.h"

#include <torch/torch.h>

namespace ivrl::agents {

torch::Tensor innate_reward(const torch::Tensor& weights, const torch::Tensor& utilities) {
  TORCH_CHECK(weights.dim() == 2 && weights.sizes() == utilities.sizes(),
              "innate_reward: weights and utilities must both be [B, K], got ", weights.sizes(), " and ",
              utilities.sizes());
  return (weights * utilities).sum(1);
}

torch::Tensor fixed_weights(int num_utilities, double value, torch::Device device) {
  TORCH_CHECK(num_utilities > 0, "fixed_weights: need at least one utility");
  return torch::full({num_utilities}, value, torch::TensorOptions().dtype(torch::kFloat32).device(device));
}

}  // namespace ivrl::agents
